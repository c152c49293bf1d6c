// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotsession.h"

#include "librarybundle.h"

#include "cpg/cpg.h"
#include "cpg/parameterlayout.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numbers>

namespace loco {

namespace {

// "10", "2.5": a time scale as a user typed it.
std::string formatScale(double scale)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", scale);
    return text;
}

constexpr std::size_t kReplyCache = 32; // requests per peer remembered for retransmissions

} // namespace

std::string SecurityEvent::toString() const
{
    return "peer " + std::to_string(peer) + " (" + (client.empty() ? "no hello" : client) + "): " + message;
}

RobotSession::RobotSession(RobotIdentity identity)
    : m_identity(std::move(identity)), m_moduleCount(m_identity.organism.moduleCount()),
      m_guard(m_identity.key), m_limiter(m_moduleCount, m_identity.hingeLimit, m_identity.maxSlew),
      m_stream(m_identity.streamBuffer), m_targets(static_cast<std::size_t>(m_moduleCount), 0.0),
      m_actual(m_targets.size(), 0.0), m_trackingFor(m_targets.size(), 0.0), m_clamped(m_targets.size(), false),
      m_diagnoser(m_moduleCount)
{
}

void RobotSession::peerConnected(int peer)
{
    m_peers[peer] = Peer{};
}

void RobotSession::peerDisconnected(int peer, std::uint64_t nowUs)
{
    (void)nowUs;
    m_peers.erase(peer);
    m_guard.forget(peer);
    if (m_uploadOwner == peer) {
        m_upload.abort();
        m_uploadOwner.reset();
    }
    if (m_motionOwner == peer && moving()) {
        if (m_detached)
            m_motionOwner.reset(); // goes on; nobody controls it now, any peer may stop it
        else
            stopMotion(StopReason::LinkLost);
    }
}

bool RobotSession::moving() const
{
    return m_state == RobotState::Armed || m_state == RobotState::Running || m_state == RobotState::Streaming;
}

void RobotSession::stopMotion(StopReason reason)
{
    m_stopReason = reason;
    m_stream.clear();
    m_motionOwner.reset();
    if (reason == StopReason::Emergency) {
        m_state = RobotState::EStopped;
        m_holdPending = true;
    } else {
        m_state = RobotState::Stopping;
    }
}

Frame RobotSession::ack(Peer &p, std::uint32_t inReplyTo)
{
    return encodeMessage(Ack{inReplyTo}, p.nextSeq++);
}

Frame RobotSession::nack(Peer &p, std::uint32_t inReplyTo, NackReason reason, std::string message)
{
    ++m_nacks;
    if (message.empty())
        message = std::string(nackReasonName(reason));
    return encodeMessage(Nack{inReplyTo, reason, std::move(message)}, p.nextSeq++);
}

Frame RobotSession::hello(Peer &p, std::uint32_t inReplyTo, std::uint64_t nowUs)
{
    Hello h;
    h.inReplyTo = inReplyTo;
    h.robotId = m_identity.robotId;
    h.firmware = m_identity.firmware;
    for (const Module &m : m_identity.organism.modules())
        h.moduleIds.push_back(static_cast<std::uint16_t>(m.id));
    h.organismName = m_identity.organism.name();
    h.canonicalGrid = m_identity.organism.canonicalGrid();
    h.organismHash = m_identity.organism.contentHash();
    h.robotTimeUs = nowUs;
    h.heartbeatTimeoutMs = m_identity.heartbeatTimeoutMs;
    h.streamBuffer = m_identity.streamBuffer;
    h.state = static_cast<std::uint8_t>(m_state);
    h.gaitHash = m_gaitHash;
    h.sessionNonce = p.sessionNonce;
    h.signaturesRequired = m_guard.signaturesRequired();
    if (m_motionOwner && moving()) {
        h.controller = m_peers.at(*m_motionOwner).client;
        h.controlledSinceUs = m_controlSinceUs;
    }
    return encodeMessage(h, p.nextSeq++);
}

std::vector<Frame> RobotSession::handle(int peer, const DecodeEvent &event, std::uint64_t nowUs)
{
    auto it = m_peers.find(peer);
    if (it == m_peers.end())
        it = m_peers.emplace(peer, Peer{}).first;
    Peer &p = it->second;
    if (!event.ok) {
        // A frame we cannot read: say so, so the sender retransmits at once
        // instead of waiting for its timeout.
        const NackReason reason = event.error == DecodeError::UnsupportedVersion ? NackReason::UnsupportedVersion
                                  : event.error == DecodeError::PayloadTooLarge  ? NackReason::PayloadTooLarge
                                                                                 : NackReason::CorruptFrame;
        return {nack(p, event.seqKnown ? event.seq : 0, reason)};
    }
    const Frame &frame = event.frame;
    if (frame.version == protocol::kOldVersion) {
        // Answered in its own version, so an old studio reads why instead of timing out.
        Frame old = nack(p, frame.seq, NackReason::UnsupportedVersion,
                         "protocol 1 peer: pairing required (this robot speaks protocol 2 with signed frames; "
                         "update the studio)");
        old.version = protocol::kOldVersion;
        return {old};
    }
    const MessageTraits *traits = messageTraits(frame.type);
    if (!traits)
        return {nack(p, frame.seq, NackReason::UnknownType,
                     "unknown message type 0x" + std::string(1, "0123456789abcdef"[frame.type >> 4]) +
                         std::string(1, "0123456789abcdef"[frame.type & 15]))};
    // Signed for this session under the robot's key (a retransmission too),
    // then: a retransmission gets its first answer, anything else must carry
    // a new counter. Refused frames do nothing, not even renew a lease.
    if (auto refused = refuse(peer, p, frame, m_guard.verify(peer, frame)))
        return *refused;
    if (traits->request) {
        if (const auto cached = p.replies.find(frame.seq); cached != p.replies.end())
            return cached->second; // a retransmission: same answer, not done twice
    }
    if (auto refused = refuse(peer, p, frame, m_guard.accept(peer, frame)))
        return *refused;
    p.lastHeardUs = nowUs;
    if (auto refused = refuse(peer, p, frame, controlledByAnother(peer, *traits)))
        return *refused;
    std::vector<Frame> replies = dispatch(peer, p, frame, nowUs);
    if (traits->request) {
        p.replies[frame.seq] = replies;
        while (p.replies.size() > kReplyCache)
            p.replies.erase(p.replies.begin());
    }
    return replies;
}

std::optional<std::vector<Frame>> RobotSession::refuse(int peer, Peer &p, const Frame &frame,
                                                       const Result<void, LinkGuard::Refusal> &passed)
{
    if (passed)
        return std::nullopt;
    const LinkGuard::Refusal *why = &passed.error();
    m_securityEvents.push_back(SecurityEvent{peer, p.client, frame.messageType(), why->reason, why->message});
    if (frame.messageType() == MessageType::Setpoints)
        return std::vector<Frame>{}; // not a request: dropped, not answered 50 times a second
    return std::vector<Frame>{nack(p, frame.seq, why->reason, why->message)};
}

// Only the controller changes a moving robot; the others watch and may emergency-stop it.
Result<void, LinkGuard::Refusal> RobotSession::controlledByAnother(int peer, const MessageTraits &traits) const
{
    if (!moving() || !m_motionOwner || *m_motionOwner == peer || !traits.controllerOnly)
        return {};
    const auto owner = m_peers.find(*m_motionOwner);
    char since[32];
    std::snprintf(since, sizeof since, "%.3f", double(m_controlSinceUs) / 1e6);
    return LinkGuard::Refusal{NackReason::Controlled,
                              "controlled by " + (owner == m_peers.end() ? std::string("another client") : owner->second.client) +
                                  " since robot time " + since + " s; watch its telemetry or use the emergency stop"};
}

std::vector<Frame> RobotSession::dispatch(int peer, Peer &p, const Frame &frame, std::uint64_t nowUs)
{
    if (messageTraits(frame.type)->sender == MessageSender::Robot)
        return {nack(p, frame.seq, NackReason::UnknownType, "robot-to-studio message sent to the robot")};
    switch (frame.messageType()) {
    case MessageType::HelloRequest: {
        const auto m = decodeHelloRequest(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (!p.hasSession || m->nonce != p.nonce) {
            // A new session: sequence numbers start again, and signatures
            // cover a fresh nonce of ours, so nothing of an old session replays.
            p.nonce = m->nonce;
            p.hasSession = true;
            p.replies.clear();
            p.sessionNonce = m_guard.newSession(peer);
        }
        p.client = m->client;
        return {hello(p, frame.seq, nowUs)};
    }
    case MessageType::UploadBegin: {
        const auto m = decodeUploadBegin(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (moving())
            return {nack(p, frame.seq, NackReason::InMotion, "cannot take a gait while moving; stop first")};
        if (m_uploadOwner && *m_uploadOwner != peer && m_upload.active())
            return {nack(p, frame.seq, NackReason::Busy)};
        if (const auto begun = m_upload.begin(m->totalSize, m->sha256); !begun)
            return {nack(p, frame.seq, begun.error(), "gait of " + std::to_string(m->totalSize) + " bytes; limit " +
                                                 std::to_string(protocol::kMaxGaitBytes))};
        m_uploadOwner = peer;
        return {ack(p, frame.seq)};
    }
    case MessageType::UploadChunk: {
        const auto m = decodeUploadChunk(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (m_upload.active() && m_uploadOwner != peer)
            return {nack(p, frame.seq, NackReason::Busy)};
        if (const auto taken = m_upload.chunk(m->offset, m->data); !taken)
            return {nack(p, frame.seq, taken.error(),
                         std::string(nackReasonName(taken.error())) + ": offset " + std::to_string(m->offset) + ", robot has " +
                             std::to_string(m_upload.received()))};
        return {ack(p, frame.seq)};
    }
    case MessageType::AuthCheck:
        // Reached only when signed right: tells a studio its pairing works.
        return {ack(p, frame.seq)};
    case MessageType::UploadCommit:
        return commit(peer, p, frame);
    case MessageType::Start:
        return start(peer, p, frame, nowUs);
    case MessageType::Stop:
        if (!decodeEmpty(frame))
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (moving() || m_state == RobotState::EStopped)
            stopMotion(StopReason::Command);
        return {ack(p, frame.seq)};
    case MessageType::ResetRequest:
        if (!decodeEmpty(frame))
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (!m_identity.allowReset)
            return {nack(p, frame.seq, NackReason::ResetRefused,
                         "reset refused: the robot was started without --allow-reset; put it back by hand")};
        if (moving() || m_state == RobotState::Stopping || m_state == RobotState::EStopped)
            return {nack(p, frame.seq, NackReason::InMotion,
                         "cannot reset while " + std::string(robotStateName(m_state)) +
                             "; stop first and wait for idle")};
        m_resetRequested = true;
        m_diagnoser.reset(); // a body back at rest starts healthy
        return {ack(p, frame.seq)};
    case MessageType::EmergencyStop:
        // Acted on before anything else and even when malformed: a garbled
        // emergency stop is still an emergency stop.
        if (m_state != RobotState::EStopped)
            stopMotion(StopReason::Emergency);
        return {ack(p, frame.seq)};
    case MessageType::SetFailed: {
        const auto m = decodeSetFailed(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        FailureScenario scenario;
        for (const FailedModule &f : m->modules) {
            if (f.moduleId < 1 || f.moduleId > m_moduleCount)
                return {nack(p, frame.seq, NackReason::BadModule,
                             "no module " + std::to_string(f.moduleId) + "; the robot has " +
                                 std::to_string(m_moduleCount))};
            scenario.set(f.moduleId, ModuleFailure{static_cast<ModuleHealth>(f.health), f.value});
        }
        m_failures = scenario;
        return {ack(p, frame.seq)};
    }
    case MessageType::SetAdaptation: {
        const auto m = decodeSetAdaptation(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        m_adapt = m->on; // off: the gait playing now goes on, no switch back
        return {ack(p, frame.seq)};
    }
    case MessageType::Heartbeat:
        if (!decodeHeartbeat(frame))
            return {nack(p, frame.seq, NackReason::Malformed)};
        return {};
    case MessageType::Setpoints: {
        const auto m = decodeSetpoints(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        if (m->targets.size() != static_cast<std::size_t>(m_moduleCount))
            return {nack(p, frame.seq, NackReason::Malformed,
                         std::to_string(m->targets.size()) + " setpoints for " + std::to_string(m_moduleCount) +
                             " modules")};
        if (m_state != RobotState::Streaming || m_motionOwner != peer)
            return {}; // stale stream frames after a stop: ignored, not an error
        m_stream.push(m->streamSeq, std::vector<double>(m->targets.begin(), m->targets.end()));
        return {};
    }
    case MessageType::TelemetryRequest: {
        const auto m = decodeTelemetryRequest(frame);
        if (!m)
            return {nack(p, frame.seq, NackReason::Malformed)};
        p.telemetryHz = std::min<std::uint16_t>(m->rateHz, 100);
        p.nextTelemetryUs = nowUs;
        return {ack(p, frame.seq)};
    }
    case MessageType::Hello:
    case MessageType::Telemetry:
    case MessageType::GaitSwitched:
    case MessageType::Diagnosis:
    case MessageType::Ack:
    case MessageType::Nack:
        break; // robot-to-studio: refused above by their traits
    }
    return {nack(p, frame.seq, NackReason::UnknownType)};
}

std::vector<Frame> RobotSession::commit(int peer, Peer &p, const Frame &frame)
{
    const auto m = decodeUploadCommit(frame);
    if (!m)
        return {nack(p, frame.seq, NackReason::Malformed)};
    if (m_upload.active() && m_uploadOwner != peer)
        return {nack(p, frame.seq, NackReason::Busy)};
    if (moving()) {
        m_upload.abort();
        return {nack(p, frame.seq, NackReason::InMotion)};
    }
    const auto bytes = m_upload.commit(m->sha256);
    if (!bytes)
        return {nack(p, frame.seq, bytes.error())};
    m_uploadOwner.reset();
    if (isLibraryBundle(*bytes))
        return commitLibrary(p, frame, *bytes, m->sha256);
    const std::string_view json(reinterpret_cast<const char *>(bytes->data()), bytes->size());
    auto gait = gaitFromJson(json, "upload");
    if (!gait)
        return {nack(p, frame.seq, NackReason::BadGait, gait.error().toString())};
    if (auto matches = checkGaitMatches(*gait, m_identity.organism, "upload"); !matches)
        return {nack(p, frame.seq, NackReason::OrganismMismatch, matches.error().message)};
    if (!makeCpg(gait->kind, gait->moduleCount, gait->parameters))
        return {nack(p, frame.seq, NackReason::BadGait, "the gait's parameters do not make a CPG")};
    m_gait = std::move(*gait);
    m_gaitHash = toHex(m->sha256);
    m_switcher.reset();
    ++m_commits;
    return {ack(p, frame.seq)};
}

std::vector<Frame> RobotSession::commitLibrary(Peer &p, const Frame &frame, std::span<const std::uint8_t> bytes,
                                               const Sha256 &sha)
{
    auto library = decodeLibraryBundle(bytes, m_identity.organism, m_identity.key);
    if (!library)
        return {nack(p, frame.seq, library.error().reason, library.error().message)};
    m_switcher.emplace(std::move(*library), m_identity.maxSlew);
    m_gait = m_switcher->startingGait();
    m_gaitHash = toHex(sha);
    ++m_commits;
    return {ack(p, frame.seq)};
}

void RobotSession::adaptTo(std::uint64_t nowUs, const FailureScenario &diagnosed)
{
    if (!m_switcher || !m_adapt || m_state != RobotState::Running || nowUs < m_startUs)
        return;
    if (auto event = m_switcher->update(nowUs, double(nowUs - m_startUs) * 1e-6, diagnosed))
        m_switches.push_back(std::move(*event));
    constexpr std::size_t kKeptSwitches = 1024; // a flapping diagnosis must not grow memory without end
    if (m_switches.size() > kKeptSwitches) {
        const std::size_t drop = m_switches.size() - kKeptSwitches;
        m_switches.erase(m_switches.begin(), m_switches.begin() + std::ptrdiff_t(drop));
        m_switchesSent -= std::min(m_switchesSent, drop);
    }
}

std::vector<Frame> RobotSession::start(int peer, Peer &p, const Frame &frame, std::uint64_t nowUs)
{
    const auto m = decodeStart(frame);
    if (!m)
        return {nack(p, frame.seq, NackReason::Malformed)};
    if (m_state == RobotState::EStopped)
        return {nack(p, frame.seq, NackReason::EStopped, "emergency stop active; send stop to clear it")};
    if (moving())
        return {nack(p, frame.seq, NackReason::InMotion)};
    if (!m_gait)
        return {nack(p, frame.seq, NackReason::NoGait)};
    if (m->mode == StartMode::Oscillators && m_gait->kind != CpgKind::Sine)
        return {nack(p, frame.seq, NackReason::ModeUnsupported,
                     "a " + std::string(cpgKindName(m_gait->kind)) +
                         " CPG couples modules; the robot runs only sine oscillators on board, stream it instead")};
    if (m->mode == StartMode::Streaming && m_identity.timeScale != 1)
        return {nack(p, frame.seq, NackReason::ModeUnsupported,
                     "this robot runs at " + formatScale(m_identity.timeScale) +
                         "x real time (--time-scale) and streamed setpoints come at the studio's wall-clock period; "
                         "stream to a robot at --time-scale 1")};
    if (m->mode == StartMode::Streaming && m->detached)
        return {nack(p, frame.seq, NackReason::ModeUnsupported,
                     "a stream comes from the studio: only oscillators run detached")};
    if (m->mode == StartMode::Streaming && (m->streamPeriodUs < 1000 || m->streamPeriodUs > 1000000))
        return {nack(p, frame.seq, NackReason::Malformed, "stream period must be 1..1000 ms")};
    m_motionOwner = peer;
    m_controlSinceUs = nowUs;
    m_stopReason = StopReason::None;
    m_startUs = std::max(nowUs, m->startTimeUs);
    m_underruns = 0;
    m_stream.clear();
    m_detached = m->detached;
    m_switches.clear();
    m_switchesSent = 0;
    if (m_switcher)
        m_switcher->restart();
    m_diagnoser.reset(); // a new motion: what the last one concluded is history
    if (m->mode == StartMode::Streaming) {
        m_state = RobotState::Streaming;
        m_streamPeriodUs = m->streamPeriodUs;
        m_nextSetpointUs = m_startUs;
    } else {
        m_state = m_startUs > nowUs ? RobotState::Armed : RobotState::Running;
    }
    return {ack(p, frame.seq)};
}

const std::vector<double> &RobotSession::control(std::uint64_t nowUs, double dt, std::span<const double> actual,
                                                 std::span<const double> rates)
{
    for (std::size_t i = 0; i < m_actual.size() && i < actual.size(); ++i)
        m_actual[i] = actual[i];
    m_lastControlUs = nowUs;

    if (moving() && m_motionOwner && !m_detached) {
        const auto owner = m_peers.find(*m_motionOwner);
        const std::uint64_t heard = owner == m_peers.end() ? 0 : owner->second.lastHeardUs;
        if (nowUs > heard + std::uint64_t(m_identity.heartbeatTimeoutMs) * 1000)
            stopMotion(StopReason::Watchdog);
    }

    switch (m_state) {
    case RobotState::Armed:
        if (nowUs >= m_startUs)
            m_state = RobotState::Running;
        else
            std::fill(m_targets.begin(), m_targets.end(), 0.0);
        break;
    case RobotState::Stopping:
    case RobotState::Idle:
        std::fill(m_targets.begin(), m_targets.end(), 0.0);
        break;
    case RobotState::EStopped:
        if (m_holdPending) {
            m_limiter.hold(m_actual);
            m_holdPending = false;
        }
        m_targets = m_limiter.commands();
        break;
    case RobotState::Streaming:
        while (nowUs >= m_nextSetpointUs) {
            if (auto next = m_stream.pop())
                m_targets = std::move(*next);
            else if (nowUs > m_startUs + 2 * m_streamPeriodUs)
                ++m_underruns; // hold the last target
            m_nextSetpointUs += m_streamPeriodUs;
        }
        break;
    case RobotState::Running:
        break;
    }
    if (m_state == RobotState::Running && m_gait) {
        // A caller's clock may lag the start it was told of: time before the
        // start is the gait's first instant, not an unsigned wrap-around.
        const double t = nowUs > m_startUs ? double(nowUs - m_startUs) * 1e-6 : 0.0;
        // Each module's oscillator (f, A, phi; ParameterLayout) as a sine.
        using L = ParameterLayout;
        const auto &q = m_gait->parameters;
        if (m_switcher)
            m_switcher->targets(t, m_targets);
        else
            for (std::size_t i = 0; i < m_targets.size() && L::phase(i) < q.size(); ++i)
                m_targets[i] = q[L::amplitude(i)] * std::sin(2 * std::numbers::pi * q[L::frequency(i)] * t + q[L::phase(i)]);
    }
    if (m_state == RobotState::EStopped)
        std::fill(m_clamped.begin(), m_clamped.end(), false);
    else
        m_clamped = m_limiter.apply(m_targets, dt);

    const auto &cmd = m_limiter.commands();
    if (m_state == RobotState::Stopping &&
        std::all_of(cmd.begin(), cmd.end(), [](double c) { return c == 0.0; }))
        m_state = RobotState::Idle;
    for (std::size_t i = 0; i < cmd.size(); ++i)
        m_trackingFor[i] = std::fabs(cmd[i] - m_actual[i]) > m_identity.trackingLimit ? m_trackingFor[i] + dt : 0.0;
    // Only while a gait drives the modules: at rest nothing is asked of
    // them, and an emergency hold is no motion to follow.
    if (!rates.empty() && (m_state == RobotState::Running || m_state == RobotState::Streaming)) {
        m_diagnoser.observe(nowUs, cmd, m_actual, rates);
        adaptTo(nowUs, m_diagnoser.scenario()); // a switch takes effect from the next period
    }
    return cmd;
}

std::vector<std::pair<int, Frame>> RobotSession::telemetryDue(std::uint64_t nowUs)
{
    std::vector<std::pair<int, Frame>> out;
    // A switch goes to every telemetry subscriber at once, not at their rate.
    for (; m_switchesSent < m_switches.size(); ++m_switchesSent)
        for (auto &[peer, p] : m_peers)
            if (p.telemetryHz > 0)
                out.emplace_back(peer, encodeMessage(m_switches[m_switchesSent], p.nextSeq++));
    for (auto &[peer, p] : m_peers) {
        if (p.telemetryHz == 0)
            continue;
        // A new diagnosis goes out at once, not at the next telemetry frame.
        if (p.diagnosisSent != m_diagnoser.changes())
            out.emplace_back(peer, diagnosisFrame(p, nowUs));
        if (nowUs < p.nextTelemetryUs)
            continue;
        p.nextTelemetryUs = std::max(p.nextTelemetryUs + 1000000 / p.telemetryHz, nowUs);
        Telemetry t;
        t.robotTimeUs = nowUs;
        t.state = static_cast<std::uint8_t>(m_state);
        t.stopReason = static_cast<std::uint8_t>(m_stopReason);
        t.gaitTime = m_state == RobotState::Running || m_state == RobotState::Streaming
                         ? static_cast<float>(nowUs > m_startUs ? double(nowUs - m_startUs) * 1e-6 : 0.0)
                         : 0.0f;
        t.streamUnderruns = m_underruns;
        t.bufferLevel = static_cast<std::uint16_t>(m_stream.size());
        const auto &cmd = m_limiter.commands();
        for (int i = 0; i < m_moduleCount; ++i) {
            const auto k = static_cast<std::size_t>(i);
            ModuleTelemetry mt;
            mt.moduleId = static_cast<std::uint16_t>(i + 1);
            mt.commanded = static_cast<float>(cmd[k]);
            mt.actual = static_cast<float>(m_actual[k]);
            const ModuleFailure f = m_failures.failure(i + 1);
            const bool disabled = f.health == ModuleHealth::Stuck || f.health == ModuleHealth::Limp;
            mt.state = static_cast<std::uint8_t>(disabled ? ModuleState::Disabled : ModuleState::Ok);
            ModuleFault fault = ModuleFault::None;
            if (disabled)
                fault = ModuleFault::Disabled;
            else if (const ModuleFault diagnosed = diagnosedFault(k); diagnosed != ModuleFault::None)
                fault = diagnosed;
            else if (m_trackingFor[k] >= m_identity.trackingTime)
                fault = ModuleFault::Tracking;
            else if (m_clamped[k])
                fault = ModuleFault::Clamped;
            mt.fault = static_cast<std::uint8_t>(fault);
            t.modules.push_back(mt);
        }
        out.emplace_back(peer, encodeMessage(t, p.nextSeq++));
        // And with telemetry once a second, so a late subscriber learns it too.
        if (nowUs >= p.diagnosisSentUs + 1000000)
            out.emplace_back(peer, diagnosisFrame(p, nowUs));
    }
    return out;
}

Frame RobotSession::diagnosisFrame(Peer &p, std::uint64_t nowUs) const
{
    Diagnosis d;
    d.robotTimeUs = nowUs;
    const auto &modules = m_diagnoser.modules();
    for (std::size_t k = 0; k < modules.size(); ++k) {
        const ModuleDiagnosis &m = modules[k];
        if (m.health == ModuleHealth::Healthy)
            continue;
        d.modules.push_back(DiagnosedModule{static_cast<std::uint16_t>(k + 1), static_cast<std::uint8_t>(m.health),
                                            static_cast<float>(m.value), m.onsetUs, m.sinceUs});
    }
    p.diagnosisSent = m_diagnoser.changes();
    p.diagnosisSentUs = nowUs;
    return encodeMessage(d, p.nextSeq++);
}

ModuleFault RobotSession::diagnosedFault(std::size_t module) const
{
    switch (m_diagnoser.modules()[module].health) {
    case ModuleHealth::Healthy: break;
    case ModuleHealth::Stuck: return ModuleFault::Stuck;
    case ModuleHealth::Limp: return ModuleFault::Limp;
    case ModuleHealth::Weak: return ModuleFault::Weak;
    }
    return ModuleFault::None;
}

} // namespace loco
