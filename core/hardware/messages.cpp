// SPDX-License-Identifier: GPL-3.0-or-later
#include "messages.h"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace loco {

namespace {

// Little-endian writer; lengths are checked by the caller's limits.
class Writer
{
public:
    void u8(std::uint8_t v) { m_out.push_back(v); }
    void u16(std::uint16_t v) { uint(v, 2); }
    void u32(std::uint32_t v) { uint(v, 4); }
    void u64(std::uint64_t v) { uint(v, 8); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void text(const std::string &s, std::size_t limit)
    {
        const std::size_t n = std::min(s.size(), limit);
        u16(static_cast<std::uint16_t>(n));
        m_out.insert(m_out.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
    }
    void bytes(const std::uint8_t *p, std::size_t n) { m_out.insert(m_out.end(), p, p + n); }
    Frame frame(MessageType type, std::uint32_t seq)
    {
        Frame f;
        f.type = static_cast<std::uint8_t>(type);
        f.seq = seq;
        f.payload = std::move(m_out);
        return f;
    }

private:
    void uint(std::uint64_t v, int n)
    {
        for (int i = 0; i < n; ++i)
            m_out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
    std::vector<std::uint8_t> m_out;
};

// Reader that latches failure: once short or over a limit, every later
// read fails too, so decoders check once at the end.
class Reader
{
public:
    explicit Reader(const Frame &f) : m_p(f.payload.data()), m_n(f.payload.size()) {}
    std::uint8_t u8() { return static_cast<std::uint8_t>(uint(1)); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(uint(2)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(uint(4)); }
    std::uint64_t u64() { return uint(8); }
    float f32() { return std::bit_cast<float>(u32()); }
    double f64() { return std::bit_cast<double>(u64()); }
    std::string text(std::size_t limit)
    {
        const std::size_t n = u16();
        if (n > limit || !need(n))
            return fail(), std::string();
        std::string s(reinterpret_cast<const char *>(m_p + m_at), n);
        m_at += n;
        return s;
    }
    void bytes(std::uint8_t *out, std::size_t n)
    {
        if (!need(n))
            return fail();
        std::memcpy(out, m_p + m_at, n);
        m_at += n;
    }
    std::size_t count(std::size_t limit)
    {
        const std::size_t n = u16();
        if (n > limit)
            fail();
        return m_ok ? n : 0;
    }
    void fail() { m_ok = false; }
    // Success only when every byte was used.
    bool done() const { return m_ok && m_at == m_n; }
    std::size_t left() const { return m_ok ? m_n - m_at : 0; }

private:
    bool need(std::size_t n) const { return m_ok && m_n - m_at >= n; }
    std::uint64_t uint(int n)
    {
        if (!need(static_cast<std::size_t>(n))) {
            m_ok = false;
            return 0;
        }
        std::uint64_t v = 0;
        for (int i = 0; i < n; ++i)
            v |= std::uint64_t(m_p[m_at + static_cast<std::size_t>(i)]) << (8 * i);
        m_at += static_cast<std::size_t>(n);
        return v;
    }
    const std::uint8_t *m_p;
    std::size_t m_n;
    std::size_t m_at = 0;
    bool m_ok = true;
};

template<typename T>
std::optional<T> finish(const Reader &r, T value)
{
    if (!r.done())
        return std::nullopt;
    return value;
}

bool is(const Frame &f, MessageType t)
{
    return f.type == static_cast<std::uint8_t>(t);
}

} // namespace

Frame encodeMessage(const HelloRequest &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.nonce);
    w.text(m.client, protocol::kMaxText);
    return w.frame(MessageType::HelloRequest, seq);
}

Frame encodeMessage(const Hello &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.inReplyTo);
    w.u8(m.protocolVersion);
    w.text(m.robotId, protocol::kMaxText);
    w.text(m.firmware, protocol::kMaxText);
    const std::size_t n = std::min(m.moduleIds.size(), protocol::kMaxModules);
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i)
        w.u16(m.moduleIds[i]);
    w.text(m.organismName, protocol::kMaxText);
    w.text(m.canonicalGrid, protocol::kMaxGridText);
    w.text(m.organismHash, protocol::kMaxText);
    w.u64(m.robotTimeUs);
    w.u32(m.heartbeatTimeoutMs);
    w.u16(m.streamBuffer);
    w.u8(m.state);
    w.text(m.gaitHash, protocol::kMaxText);
    w.u64(m.sessionNonce);
    w.u8(m.signaturesRequired ? 1 : 0);
    w.text(m.controller, protocol::kMaxText);
    w.u64(m.controlledSinceUs);
    return w.frame(MessageType::Hello, seq);
}

Frame encodeMessage(const UploadBegin &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.totalSize);
    w.bytes(m.sha256.data(), m.sha256.size());
    return w.frame(MessageType::UploadBegin, seq);
}

Frame encodeMessage(const UploadChunk &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.offset);
    const std::size_t n = std::min(m.data.size(), protocol::kMaxChunk);
    w.u16(static_cast<std::uint16_t>(n));
    w.bytes(m.data.data(), n);
    return w.frame(MessageType::UploadChunk, seq);
}

Frame encodeMessage(const UploadCommit &m, std::uint32_t seq)
{
    Writer w;
    w.bytes(m.sha256.data(), m.sha256.size());
    return w.frame(MessageType::UploadCommit, seq);
}

Frame encodeMessage(const Start &m, std::uint32_t seq)
{
    Writer w;
    w.u8(static_cast<std::uint8_t>(m.mode));
    w.u64(m.startTimeUs);
    w.u32(m.streamPeriodUs);
    if (m.detached)
        w.u8(1); // flags; absent when none, so older robots read an ordinary start
    return w.frame(MessageType::Start, seq);
}

Frame encodeMessage(const SetFailed &m, std::uint32_t seq)
{
    Writer w;
    const std::size_t n = std::min(m.modules.size(), protocol::kMaxModules);
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
        w.u16(m.modules[i].moduleId);
        w.u8(m.modules[i].health);
        w.f64(m.modules[i].value);
    }
    return w.frame(MessageType::SetFailed, seq);
}

Frame encodeMessage(const Heartbeat &m, std::uint32_t seq)
{
    Writer w;
    w.u64(m.clientTimeUs);
    return w.frame(MessageType::Heartbeat, seq);
}

Frame encodeMessage(const Setpoints &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.streamSeq);
    const std::size_t n = std::min(m.targets.size(), protocol::kMaxModules);
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i)
        w.f32(m.targets[i]);
    return w.frame(MessageType::Setpoints, seq);
}

Frame encodeMessage(const TelemetryRequest &m, std::uint32_t seq)
{
    Writer w;
    w.u16(m.rateHz);
    return w.frame(MessageType::TelemetryRequest, seq);
}

Frame encodeMessage(const Telemetry &m, std::uint32_t seq)
{
    Writer w;
    w.u64(m.robotTimeUs);
    w.u8(m.state);
    w.u8(m.stopReason);
    w.f32(m.gaitTime);
    w.u32(m.streamUnderruns);
    w.u16(m.bufferLevel);
    const std::size_t n = std::min(m.modules.size(), protocol::kMaxModules);
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const ModuleTelemetry &t = m.modules[i];
        w.u16(t.moduleId);
        w.f32(t.commanded);
        w.f32(t.actual);
        w.u8(t.state);
        w.u8(t.fault);
    }
    return w.frame(MessageType::Telemetry, seq);
}

Frame encodeMessage(const SetAdaptation &m, std::uint32_t seq)
{
    Writer w;
    w.u8(m.on ? 1 : 0);
    return w.frame(MessageType::SetAdaptation, seq);
}

Frame encodeMessage(const GaitSwitched &m, std::uint32_t seq)
{
    Writer w;
    w.u64(m.robotTimeUs);
    w.text(m.scenario, protocol::kMaxText);
    w.u8(static_cast<std::uint8_t>(m.choice));
    w.u16(m.entryIndex);
    w.text(m.note, protocol::kMaxText);
    return w.frame(MessageType::GaitSwitched, seq);
}

Frame encodeMessage(const Diagnosis &m, std::uint32_t seq)
{
    Writer w;
    w.u64(m.robotTimeUs);
    const std::size_t n = std::min(m.modules.size(), protocol::kMaxModules);
    w.u16(static_cast<std::uint16_t>(n));
    for (std::size_t i = 0; i < n; ++i) {
        const DiagnosedModule &d = m.modules[i];
        w.u16(d.moduleId);
        w.u8(d.health);
        w.f32(d.value);
        w.u64(d.onsetUs);
        w.u64(d.sinceUs);
    }
    return w.frame(MessageType::Diagnosis, seq);
}

Frame encodeMessage(const Ack &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.inReplyTo);
    return w.frame(MessageType::Ack, seq);
}

Frame encodeMessage(const Nack &m, std::uint32_t seq)
{
    Writer w;
    w.u32(m.inReplyTo);
    w.u16(static_cast<std::uint16_t>(m.reason));
    w.text(m.message, protocol::kMaxText);
    return w.frame(MessageType::Nack, seq);
}

Frame encodeEmpty(MessageType type, std::uint32_t seq)
{
    Frame f;
    f.type = static_cast<std::uint8_t>(type);
    f.seq = seq;
    return f;
}

std::optional<HelloRequest> decodeHelloRequest(const Frame &f)
{
    if (!is(f, MessageType::HelloRequest))
        return std::nullopt;
    Reader r(f);
    HelloRequest m;
    m.nonce = r.u32();
    m.client = r.text(protocol::kMaxText);
    return finish(r, std::move(m));
}

std::optional<Hello> decodeHello(const Frame &f)
{
    if (!is(f, MessageType::Hello))
        return std::nullopt;
    Reader r(f);
    Hello m;
    m.inReplyTo = r.u32();
    m.protocolVersion = r.u8();
    m.robotId = r.text(protocol::kMaxText);
    m.firmware = r.text(protocol::kMaxText);
    const std::size_t n = r.count(protocol::kMaxModules);
    for (std::size_t i = 0; i < n; ++i)
        m.moduleIds.push_back(r.u16());
    m.organismName = r.text(protocol::kMaxText);
    m.canonicalGrid = r.text(protocol::kMaxGridText);
    m.organismHash = r.text(protocol::kMaxText);
    m.robotTimeUs = r.u64();
    m.heartbeatTimeoutMs = r.u32();
    m.streamBuffer = r.u16();
    m.state = r.u8();
    m.gaitHash = r.text(protocol::kMaxText);
    m.sessionNonce = r.u64();
    m.signaturesRequired = r.u8() != 0;
    m.controller = r.text(protocol::kMaxText);
    m.controlledSinceUs = r.u64();
    return finish(r, std::move(m));
}

std::optional<UploadBegin> decodeUploadBegin(const Frame &f)
{
    if (!is(f, MessageType::UploadBegin))
        return std::nullopt;
    Reader r(f);
    UploadBegin m;
    m.totalSize = r.u32();
    r.bytes(m.sha256.data(), m.sha256.size());
    return finish(r, m);
}

std::optional<UploadChunk> decodeUploadChunk(const Frame &f)
{
    if (!is(f, MessageType::UploadChunk))
        return std::nullopt;
    Reader r(f);
    UploadChunk m;
    m.offset = r.u32();
    const std::size_t n = r.count(protocol::kMaxChunk);
    if (n > r.left())
        return std::nullopt;
    m.data.resize(n);
    r.bytes(m.data.data(), n);
    return finish(r, std::move(m));
}

std::optional<UploadCommit> decodeUploadCommit(const Frame &f)
{
    if (!is(f, MessageType::UploadCommit))
        return std::nullopt;
    Reader r(f);
    UploadCommit m;
    r.bytes(m.sha256.data(), m.sha256.size());
    return finish(r, m);
}

std::optional<Start> decodeStart(const Frame &f)
{
    if (!is(f, MessageType::Start))
        return std::nullopt;
    Reader r(f);
    Start m;
    const std::uint8_t mode = r.u8();
    if (mode != std::uint8_t(StartMode::Oscillators) && mode != std::uint8_t(StartMode::Streaming))
        r.fail();
    m.mode = static_cast<StartMode>(mode);
    m.startTimeUs = r.u64();
    m.streamPeriodUs = r.u32();
    if (r.left() > 0) {
        const std::uint8_t flags = r.u8();
        if (flags & ~1u)
            r.fail(); // a flag this version does not know: refused, not ignored
        m.detached = flags & 1u;
    }
    return finish(r, m);
}

std::optional<SetFailed> decodeSetFailed(const Frame &f)
{
    if (!is(f, MessageType::SetFailed))
        return std::nullopt;
    Reader r(f);
    SetFailed m;
    const std::size_t n = r.count(protocol::kMaxModules);
    for (std::size_t i = 0; i < n; ++i) {
        FailedModule fm;
        fm.moduleId = r.u16();
        fm.health = r.u8();
        fm.value = r.f64();
        if (fm.health > 3 || !std::isfinite(fm.value))
            r.fail();
        m.modules.push_back(fm);
    }
    return finish(r, std::move(m));
}

std::optional<Heartbeat> decodeHeartbeat(const Frame &f)
{
    if (!is(f, MessageType::Heartbeat))
        return std::nullopt;
    Reader r(f);
    Heartbeat m;
    m.clientTimeUs = r.u64();
    return finish(r, m);
}

std::optional<Setpoints> decodeSetpoints(const Frame &f)
{
    if (!is(f, MessageType::Setpoints))
        return std::nullopt;
    Reader r(f);
    Setpoints m;
    m.streamSeq = r.u32();
    const std::size_t n = r.count(protocol::kMaxModules);
    for (std::size_t i = 0; i < n; ++i) {
        const float v = r.f32();
        if (!std::isfinite(v))
            r.fail();
        m.targets.push_back(v);
    }
    return finish(r, std::move(m));
}

std::optional<TelemetryRequest> decodeTelemetryRequest(const Frame &f)
{
    if (!is(f, MessageType::TelemetryRequest))
        return std::nullopt;
    Reader r(f);
    TelemetryRequest m;
    m.rateHz = r.u16();
    return finish(r, m);
}

std::optional<Telemetry> decodeTelemetry(const Frame &f)
{
    if (!is(f, MessageType::Telemetry))
        return std::nullopt;
    Reader r(f);
    Telemetry m;
    m.robotTimeUs = r.u64();
    m.state = r.u8();
    m.stopReason = r.u8();
    m.gaitTime = r.f32();
    m.streamUnderruns = r.u32();
    m.bufferLevel = r.u16();
    const std::size_t n = r.count(protocol::kMaxModules);
    for (std::size_t i = 0; i < n; ++i) {
        ModuleTelemetry t;
        t.moduleId = r.u16();
        t.commanded = r.f32();
        t.actual = r.f32();
        t.state = r.u8();
        t.fault = r.u8();
        m.modules.push_back(t);
    }
    return finish(r, std::move(m));
}

std::optional<Diagnosis> decodeDiagnosis(const Frame &f)
{
    if (!is(f, MessageType::Diagnosis))
        return std::nullopt;
    Reader r(f);
    Diagnosis m;
    m.robotTimeUs = r.u64();
    const std::size_t n = r.count(protocol::kMaxModules);
    for (std::size_t i = 0; i < n; ++i) {
        DiagnosedModule d;
        d.moduleId = r.u16();
        d.health = r.u8();
        d.value = r.f32();
        d.onsetUs = r.u64();
        d.sinceUs = r.u64();
        // Only failed modules are listed, each a mode the protocol knows.
        if (d.moduleId == 0 || d.health < 1 || d.health > 3 || !std::isfinite(d.value))
            r.fail();
        m.modules.push_back(d);
    }
    return finish(r, std::move(m));
}

std::optional<Ack> decodeAck(const Frame &f)
{
    if (!is(f, MessageType::Ack))
        return std::nullopt;
    Reader r(f);
    Ack m;
    m.inReplyTo = r.u32();
    return finish(r, m);
}

std::optional<Nack> decodeNack(const Frame &f)
{
    if (!is(f, MessageType::Nack))
        return std::nullopt;
    Reader r(f);
    Nack m;
    m.inReplyTo = r.u32();
    m.reason = static_cast<NackReason>(r.u16());
    m.message = r.text(protocol::kMaxText);
    return finish(r, std::move(m));
}

bool decodeEmpty(const Frame &f)
{
    return f.payload.empty();
}

std::string toHex(const Sha256 &digest)
{
    static const char digits[] = "0123456789abcdef";
    std::string s;
    for (const std::uint8_t b : digest) {
        s.push_back(digits[b >> 4]);
        s.push_back(digits[b & 15]);
    }
    return s;
}

std::optional<Sha256> sha256FromHex(const std::string &hex)
{
    if (hex.size() != 64)
        return std::nullopt;
    Sha256 out{};
    auto nibble = [](char c) -> int {
        if (c >= '0' && c <= '9')
            return c - '0';
        if (c >= 'a' && c <= 'f')
            return c - 'a' + 10;
        if (c >= 'A' && c <= 'F')
            return c - 'A' + 10;
        return -1;
    };
    for (std::size_t i = 0; i < 32; ++i) {
        const int hi = nibble(hex[2 * i]), lo = nibble(hex[2 * i + 1]);
        if (hi < 0 || lo < 0)
            return std::nullopt;
        out[i] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    return out;
}

std::string_view nackReasonName(NackReason reason)
{
    switch (reason) {
    case NackReason::Malformed: return "malformed payload";
    case NackReason::UnknownType: return "unknown message type";
    case NackReason::UnsupportedVersion: return "unsupported protocol version";
    case NackReason::CorruptFrame: return "corrupted frame";
    case NackReason::PayloadTooLarge: return "payload too large";
    case NackReason::NotUploading: return "no upload in progress";
    case NackReason::BadOffset: return "chunk offset out of order";
    case NackReason::Incomplete: return "upload incomplete";
    case NackReason::HashMismatch: return "gait hash mismatch";
    case NackReason::OrganismMismatch: return "gait is for another organism";
    case NackReason::BadGait: return "gait file invalid";
    case NackReason::NoGait: return "no gait committed";
    case NackReason::ModeUnsupported: return "start mode unsupported for this gait";
    case NackReason::InMotion: return "robot is moving";
    case NackReason::BadModule: return "no such module";
    case NackReason::Busy: return "another client is uploading";
    case NackReason::EStopped: return "emergency stop active";
    case NackReason::SignatureRequired: return "signature required";
    case NackReason::BadSignature: return "bad signature";
    case NackReason::Replayed: return "replayed frame";
    case NackReason::Controlled: return "controlled by another client";
    case NackReason::ResetRefused: return "reset refused";
    }
    return "unknown reason";
}

std::string_view robotStateName(RobotState state)
{
    switch (state) {
    case RobotState::Idle: return "idle";
    case RobotState::Armed: return "armed";
    case RobotState::Running: return "running";
    case RobotState::Streaming: return "streaming";
    case RobotState::Stopping: return "stopping";
    case RobotState::EStopped: return "estopped";
    }
    return "unknown";
}

std::string_view stopReasonName(StopReason reason)
{
    switch (reason) {
    case StopReason::None: return "none";
    case StopReason::Command: return "command";
    case StopReason::Watchdog: return "watchdog";
    case StopReason::Emergency: return "emergency";
    case StopReason::LinkLost: return "link-lost";
    case StopReason::StreamEnded: return "stream-ended";
    }
    return "unknown";
}

std::optional<SetAdaptation> decodeSetAdaptation(const Frame &f)
{
    if (!is(f, MessageType::SetAdaptation))
        return std::nullopt;
    Reader r(f);
    const std::uint8_t on = r.u8();
    if (on > 1)
        r.fail();
    return finish(r, SetAdaptation{on == 1});
}

std::optional<GaitSwitched> decodeGaitSwitched(const Frame &f)
{
    if (!is(f, MessageType::GaitSwitched))
        return std::nullopt;
    Reader r(f);
    GaitSwitched m;
    m.robotTimeUs = r.u64();
    m.scenario = r.text(protocol::kMaxText);
    const std::uint8_t choice = r.u8();
    if (choice > std::uint8_t(SwitchChoice::Kept))
        r.fail();
    m.choice = static_cast<SwitchChoice>(choice);
    m.entryIndex = r.u16();
    m.note = r.text(protocol::kMaxText);
    return finish(r, std::move(m));
}

std::string_view switchChoiceName(SwitchChoice choice)
{
    switch (choice) {
    case SwitchChoice::Entry: return "entry";
    case SwitchChoice::Robust: return "robust";
    case SwitchChoice::Kept: return "kept";
    }
    return "unknown";
}

std::string_view moduleFaultName(ModuleFault fault)
{
    switch (fault) {
    case ModuleFault::None: return "none";
    case ModuleFault::Tracking: return "tracking";
    case ModuleFault::Disabled: return "disabled";
    case ModuleFault::Clamped: return "clamped";
    case ModuleFault::Stuck: return "stuck";
    case ModuleFault::Limp: return "limp";
    case ModuleFault::Weak: return "weak";
    }
    return "unknown";
}

std::string describeDiagnosedModule(const DiagnosedModule &d)
{
    const char *mode = d.health == 1 ? "stuck" : d.health == 2 ? "limp" : d.health == 3 ? "weak" : "healthy";
    char text[160];
    if (d.health == 1)
        std::snprintf(text, sizeof text, "module %u stuck at %.2f rad since %.2f s (onset %.2f s)", unsigned(d.moduleId),
                      double(d.value), double(d.sinceUs) * 1e-6, double(d.onsetUs) * 1e-6);
    else if (d.health == 3)
        std::snprintf(text, sizeof text, "module %u weak (%.0f %% of its motion) since %.2f s (onset %.2f s)",
                      unsigned(d.moduleId), double(d.value) * 100, double(d.sinceUs) * 1e-6, double(d.onsetUs) * 1e-6);
    else
        std::snprintf(text, sizeof text, "module %u %s since %.2f s (onset %.2f s)", unsigned(d.moduleId), mode,
                      double(d.sinceUs) * 1e-6, double(d.onsetUs) * 1e-6);
    return text;
}

} // namespace loco
