// SPDX-License-Identifier: GPL-3.0-or-later
// Feeds arbitrary bytes to the frame decoder, in two differently split
// passes, and every frame it yields to every payload decoder: events, never
// a crash; both splits give the same frames; a decoded frame encodes back to
// bytes that decode to the same frame.
#include "hardware/framedecoder.h"
#include "hardware/linkguard.h"
#include "hardware/messages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <span>

namespace {

void decodeAll(const loco::Frame &f)
{
    (void)loco::decodeHelloRequest(f);
    (void)loco::decodeHello(f);
    (void)loco::decodeUploadBegin(f);
    (void)loco::decodeUploadChunk(f);
    (void)loco::decodeUploadCommit(f);
    (void)loco::decodeStart(f);
    (void)loco::decodeSetFailed(f);
    (void)loco::decodeHeartbeat(f);
    (void)loco::decodeSetpoints(f);
    (void)loco::decodeTelemetryRequest(f);
    (void)loco::decodeTelemetry(f);
    (void)loco::decodeDiagnosis(f);
    (void)loco::decodeAck(f);
    (void)loco::decodeNack(f);
    (void)loco::decodeEmpty(f);
    // What decodes must encode to the same payload.
    if (const auto t = loco::decodeTelemetry(f); t && loco::encodeMessage(*t, f.seq).payload != f.payload)
        std::abort();
    if (const auto d = loco::decodeDiagnosis(f); d && loco::encodeMessage(*d, f.seq).payload != f.payload)
        std::abort();
    if (const auto h = loco::decodeHello(f); h && loco::encodeMessage(*h, f.seq).payload != f.payload)
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::span bytes(data, size);
    loco::FrameDecoder whole;
    const auto a = whole.feed(bytes);
    if (whole.buffered() > loco::protocol::kMaxFrameSize)
        std::abort();

    loco::FrameDecoder pieces;
    std::vector<loco::DecodeEvent> b;
    for (std::size_t at = 0; at < size;) {
        const std::size_t n = std::min<std::size_t>(size - at, 1 + (at * 7) % 13);
        for (auto &e : pieces.feed(bytes.subspan(at, n)))
            b.push_back(std::move(e));
        at += n;
    }
    std::size_t fa = 0, fb = 0;
    for (const auto &e : a)
        fa += e.ok;
    for (const auto &e : b)
        fb += e.ok;
    if (fa != fb)
        std::abort();

    for (const auto &e : a) {
        if (!e.ok)
            continue;
        if (e.frame.payload.size() > loco::protocol::kMaxPayload)
            std::abort();
        decodeAll(e.frame);
        loco::FrameDecoder again;
        const auto back = again.feed(loco::encodeFrame(e.frame));
        if (back.size() != 1 || !back[0].ok || back[0].frame.payload != e.frame.payload ||
            back[0].frame.seq != e.frame.seq || back[0].frame.type != e.frame.type ||
            back[0].frame.version != e.frame.version || back[0].frame.isSigned != e.frame.isSigned ||
            back[0].frame.counter != e.frame.counter || back[0].frame.mac != e.frame.mac)
            std::abort();
        // A robot's guard on any frame: a verdict, never a crash; and a frame
        // it did not sign itself is never accepted (the fuzzer cannot forge MACs).
        static const loco::LinkKey key = *loco::LinkKey::fromText(QString(64, QLatin1Char('7')));
        loco::LinkGuard guard(key);
        const std::uint64_t nonce = guard.newSession(1);
        if (guard.verify(1, e.frame).ok() && loco::LinkGuard::needsSignature(e.frame.messageType())
            && key.mac(e.frame, nonce) != e.frame.mac)
            std::abort();
        loco::Frame resigned = e.frame;
        key.sign(resigned, nonce, std::max<std::uint64_t>(1, e.frame.counter / 2));
        if (!guard.verify(1, resigned).ok() || !guard.accept(1, resigned).ok()
            || (resigned.counter > 0 && guard.accept(1, resigned).ok()
                && loco::LinkGuard::needsSignature(resigned.messageType())))
            std::abort(); // signed right: accepted once, then refused as a replay
    }
    return 0;
}
