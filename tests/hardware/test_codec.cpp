// SPDX-License-Identifier: GPL-3.0-or-later
// The frame codec and message payloads: what goes on the wire comes back
// exactly, and damaged or hostile bytes never come back as a frame.
#include "hardware/crc32.h"
#include "hardware/framedecoder.h"
#include "hardware/linkguard.h"
#include "hardware/linkkey.h"
#include "hardware/messages.h"
#include "hardware/messagetraits.h"

#include <gtest/gtest.h>

#include <cstring>
#include <iterator>
#include <set>
#include <string>

using namespace loco;

namespace {

std::vector<std::uint8_t> bytesOf(const std::string &s)
{
    return {s.begin(), s.end()};
}

Frame sampleFrame(std::uint32_t seq, std::size_t size)
{
    Frame f;
    f.type = static_cast<std::uint8_t>(MessageType::UploadChunk);
    f.seq = seq;
    for (std::size_t i = 0; i < size; ++i)
        f.payload.push_back(static_cast<std::uint8_t>(i * 7 + seq));
    return f;
}

std::vector<Frame> framesOf(const std::vector<DecodeEvent> &events)
{
    std::vector<Frame> out;
    for (const DecodeEvent &e : events)
        if (e.ok)
            out.push_back(e.frame);
    return out;
}

} // namespace

TEST(Crc32, StandardCheckValue)
{
    EXPECT_EQ(crc32(bytesOf("123456789")), 0xCBF43926u);
    EXPECT_EQ(crc32(bytesOf("")), 0u);
    EXPECT_EQ(crc32(bytesOf("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

TEST(FrameCodec, RoundTripWholeAndByteByByte)
{
    const Frame f = sampleFrame(42, 300);
    const auto wire = encodeFrame(f);
    ASSERT_EQ(wire.size(), protocol::kHeaderSize + 300 + protocol::kTrailerSize);
    FrameDecoder whole;
    auto frames = framesOf(whole.feed(wire));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].seq, 42u);
    EXPECT_EQ(frames[0].payload, f.payload);

    FrameDecoder split;
    std::vector<Frame> got;
    for (const std::uint8_t b : wire)
        for (Frame &x : framesOf(split.feed(std::span(&b, 1))))
            got.push_back(std::move(x));
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].payload, f.payload);
    EXPECT_EQ(split.buffered(), 0u);
}

TEST(FrameCodec, SkipsGarbageBetweenFrames)
{
    std::vector<std::uint8_t> stream = bytesOf("noise LOC LOCOx");
    for (std::uint32_t s = 1; s <= 3; ++s) {
        const auto w = encodeFrame(sampleFrame(s, 10 * s));
        stream.insert(stream.end(), w.begin(), w.end());
        stream.push_back(0xFF);
    }
    FrameDecoder d;
    const auto frames = framesOf(d.feed(stream));
    ASSERT_EQ(frames.size(), 3u);
    for (std::uint32_t s = 1; s <= 3; ++s)
        EXPECT_EQ(frames[s - 1].seq, s);
    EXPECT_GT(d.garbageBytes(), 0u);
}

// Every single-bit error anywhere in a frame is caught, and the frame
// after it still decodes: one bad bit costs at most one frame.
TEST(FrameCodec, EveryBitFlipIsDetectedAndTheNextFrameSurvives)
{
    const Frame f = sampleFrame(7, 40);
    const auto wire = encodeFrame(f);
    const auto next = encodeFrame(sampleFrame(8, 5));
    int detected = 0;
    for (std::size_t i = 0; i < wire.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            auto bad = wire;
            bad[i] ^= static_cast<std::uint8_t>(1u << bit);
            bad.insert(bad.end(), next.begin(), next.end());
            FrameDecoder d;
            const auto events = d.feed(bad);
            const auto frames = framesOf(events);
            ASSERT_EQ(frames.size(), 1u) << "byte " << i << " bit " << bit;
            EXPECT_EQ(frames[0].seq, 8u);
            detected += events.size() > 1 || i < 4 ? 1 : 0;
        }
    }
    EXPECT_GT(detected, 0);
}

TEST(FrameCodec, RefusesOversizedLengthAndOtherVersions)
{
    auto wire = encodeFrame(sampleFrame(1, 4));
    // Rewrite the length to above the limit and fix the header CRC, as a
    // hostile peer would.
    const std::uint32_t huge = protocol::kMaxPayload + 1;
    std::memcpy(wire.data() + 12, &huge, 4);
    const std::uint32_t hcrc = crc32(std::span(wire.data(), 16));
    std::memcpy(wire.data() + 16, &hcrc, 4);
    FrameDecoder d;
    auto events = d.feed(wire);
    ASSERT_FALSE(events.empty());
    EXPECT_FALSE(events[0].ok);
    EXPECT_EQ(events[0].error, DecodeError::PayloadTooLarge);
    EXPECT_TRUE(events[0].seqKnown);
    EXPECT_TRUE(framesOf(events).empty());

    auto v3 = encodeFrame(sampleFrame(2, 4));
    v3[4] = 3;
    const std::uint32_t crc3 = crc32(std::span(v3.data(), 16));
    std::memcpy(v3.data() + 16, &crc3, 4);
    FrameDecoder d2;
    events = d2.feed(v3);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events[0].error, DecodeError::UnsupportedVersion);
}

// Protocol 2's signed frames: the auth block travels after the payload
// under the frame CRC; a protocol 1 frame still decodes, as version 1.
TEST(FrameCodec, SignedFramesAndProtocol1Frames)
{
    const LinkKey key = *LinkKey::fromText(QString(64, QLatin1Char('a')));
    Frame f = sampleFrame(9, 40);
    key.sign(f, 0x1122334455667788ull, 7);
    const auto wire = encodeFrame(f);
    EXPECT_EQ(wire.size(), protocol::kHeaderSize + 40 + protocol::kAuthSize + protocol::kTrailerSize);
    EXPECT_EQ(wire[6] & protocol::kSignedFlag, protocol::kSignedFlag);
    FrameDecoder d;
    const auto frames = framesOf(d.feed(wire));
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_TRUE(frames[0].isSigned);
    EXPECT_EQ(frames[0].counter, 7u);
    EXPECT_EQ(frames[0].payload, f.payload);
    EXPECT_TRUE(key.verify(frames[0], 0x1122334455667788ull));
    EXPECT_FALSE(key.verify(frames[0], 0x1122334455667789ull)); // another session
    Frame tampered = frames[0];
    tampered.payload[3] ^= 1;
    EXPECT_FALSE(key.verify(tampered, 0x1122334455667788ull));
    Frame recounted = frames[0];
    recounted.counter = 8;
    EXPECT_FALSE(key.verify(recounted, 0x1122334455667788ull));

    Frame old = sampleFrame(3, 4);
    old.version = protocol::kOldVersion;
    FrameDecoder d1;
    const auto olds = framesOf(d1.feed(encodeFrame(old)));
    ASSERT_EQ(olds.size(), 1u);
    EXPECT_EQ(olds[0].version, protocol::kOldVersion);
    EXPECT_FALSE(olds[0].isSigned);
}

TEST(FrameCodec, BufferStaysBoundedUnderFlood)
{
    FrameDecoder d;
    std::vector<std::uint8_t> flood(100000, 'L');
    d.feed(flood);
    EXPECT_LE(d.buffered(), protocol::kMaxFrameSize);
}

TEST(Messages, RoundTrips)
{
    Hello h;
    h.inReplyTo = 9;
    h.robotId = "bot";
    h.firmware = "fw 1";
    h.moduleIds = {1, 2, 3};
    h.organismName = "snake3";
    h.canonicalGrid = ">>>\n";
    h.organismHash = std::string(64, 'a');
    h.robotTimeUs = 123456789012ull;
    h.heartbeatTimeoutMs = 1000;
    h.streamBuffer = 8;
    h.state = 2;
    h.gaitHash = std::string(64, 'b');
    const auto h2 = decodeHello(encodeMessage(h, 1));
    ASSERT_TRUE(h2);
    EXPECT_EQ(h2->moduleIds, h.moduleIds);
    EXPECT_EQ(h2->canonicalGrid, h.canonicalGrid);
    EXPECT_EQ(h2->robotTimeUs, h.robotTimeUs);
    EXPECT_EQ(h2->gaitHash, h.gaitHash);

    Telemetry t;
    t.robotTimeUs = 5;
    t.state = 3;
    t.modules = {{1, 0.5f, 0.25f, 0, 1}, {2, -0.5f, -0.25f, 1, 2}};
    const auto t2 = decodeTelemetry(encodeMessage(t, 2));
    ASSERT_TRUE(t2);
    ASSERT_EQ(t2->modules.size(), 2u);
    EXPECT_EQ(t2->modules[1].commanded, -0.5f);
    EXPECT_EQ(t2->modules[1].fault, 2);

    UploadChunk c{100, {1, 2, 3}};
    const auto c2 = decodeUploadChunk(encodeMessage(c, 3));
    ASSERT_TRUE(c2);
    EXPECT_EQ(c2->offset, 100u);
    EXPECT_EQ(c2->data, c.data);

    Nack n{4, NackReason::OrganismMismatch, "no"};
    const auto n2 = decodeNack(encodeMessage(n, 4));
    ASSERT_TRUE(n2);
    EXPECT_EQ(n2->reason, NackReason::OrganismMismatch);
    EXPECT_EQ(n2->message, "no");

    SetFailed sf{{{2, 1, 0.3}}};
    const auto sf2 = decodeSetFailed(encodeMessage(sf, 5));
    ASSERT_TRUE(sf2);
    EXPECT_EQ(sf2->modules[0].value, 0.3);

    Start s{StartMode::Streaming, 77, 20000};
    const auto s2 = decodeStart(encodeMessage(s, 6));
    ASSERT_TRUE(s2);
    EXPECT_EQ(s2->mode, StartMode::Streaming);
    EXPECT_EQ(s2->streamPeriodUs, 20000u);
    EXPECT_FALSE(s2->detached);
    EXPECT_EQ(encodeMessage(s, 6).payload.size(), 13u); // no flags byte: what older robots read

    Start detached{StartMode::Oscillators, 0, 0, true};
    Frame df = encodeMessage(detached, 7);
    const auto d2 = decodeStart(df);
    ASSERT_TRUE(d2);
    EXPECT_TRUE(d2->detached);
    df.payload.back() = 2; // a flag this version does not know
    EXPECT_FALSE(decodeStart(df));
}

TEST(Messages, GaitLibraryMessagesRoundTrip)
{
    for (bool on : {false, true}) {
        const auto a = decodeSetAdaptation(encodeMessage(SetAdaptation{on}, 1));
        ASSERT_TRUE(a);
        EXPECT_EQ(a->on, on);
    }
    Frame bad = encodeMessage(SetAdaptation{true}, 1);
    bad.payload[0] = 2;
    EXPECT_FALSE(decodeSetAdaptation(bad));

    const GaitSwitched g{5400000, "3:stuck=0.02", SwitchChoice::Entry, 4, "entry 4 (3:stuck=0)"};
    const auto g2 = decodeGaitSwitched(encodeMessage(g, 2));
    ASSERT_TRUE(g2);
    EXPECT_EQ(g2->robotTimeUs, g.robotTimeUs);
    EXPECT_EQ(g2->scenario, g.scenario);
    EXPECT_EQ(g2->choice, SwitchChoice::Entry);
    EXPECT_EQ(g2->entryIndex, 4);
    EXPECT_EQ(g2->note, g.note);
    Frame unknownChoice = encodeMessage(g, 2);
    unknownChoice.payload[8 + 2 + g.scenario.size()] = 3;
    EXPECT_FALSE(decodeGaitSwitched(unknownChoice));
    EXPECT_STREQ(messageTypeName(MessageType::GaitSwitched), "gait-switched");
    EXPECT_STREQ(messageTypeName(MessageType::SetAdaptation), "set-adaptation");
}

TEST(Messages, RefuseTruncatedTrailingAndWrongType)
{
    Frame f = encodeMessage(Setpoints{1, {0.1f, 0.2f}}, 1);
    EXPECT_TRUE(decodeSetpoints(f));
    Frame shortFrame = f;
    shortFrame.payload.pop_back();
    EXPECT_FALSE(decodeSetpoints(shortFrame));
    Frame longFrame = f;
    longFrame.payload.push_back(0);
    EXPECT_FALSE(decodeSetpoints(longFrame));
    EXPECT_FALSE(decodeHello(f));
    // A count above the limit is refused before anything is allocated.
    Frame many = encodeMessage(Setpoints{1, {}}, 1);
    many.payload[4] = 0xFF;
    many.payload[5] = 0xFF;
    EXPECT_FALSE(decodeSetpoints(many));
    // Not-a-number setpoints never reach a robot.
    Frame nan = encodeMessage(Setpoints{1, {std::numeric_limits<float>::quiet_NaN()}}, 1);
    EXPECT_FALSE(decodeSetpoints(nan));
}

// The robot's diagnosis (0x42): what it sends is what the studio reads,
// bounded, and nothing but failed modules of a known mode.
TEST(Messages, DiagnosisRoundTripsAndRefusesWhatNoRobotSends)
{
    Diagnosis d;
    d.robotTimeUs = 5410000;
    d.modules = {{3, 1, 0.02f, 5000000, 5410000}, {1, 2, 0.0f, 7000000, 7600000}, {4, 3, 0.25f, 8000000, 9100000}};
    const Frame f = encodeMessage(d, 9);
    EXPECT_EQ(f.messageType(), MessageType::Diagnosis);
    const auto back = decodeDiagnosis(f);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->robotTimeUs, d.robotTimeUs);
    EXPECT_EQ(back->modules, d.modules);
    EXPECT_EQ(describeDiagnosedModule(back->modules[0]), "module 3 stuck at 0.02 rad since 5.41 s (onset 5.00 s)");
    EXPECT_TRUE(decodeDiagnosis(encodeMessage(Diagnosis{42, {}}, 1))); // all healthy: an empty list

    Frame trailing = f;
    trailing.payload.push_back(0);
    EXPECT_FALSE(decodeDiagnosis(trailing));
    Frame truncated = f;
    truncated.payload.pop_back();
    EXPECT_FALSE(decodeDiagnosis(truncated));
    Frame many = encodeMessage(Diagnosis{1, {}}, 1);
    many.payload[8] = 0xFF; // count above kMaxModules
    EXPECT_FALSE(decodeDiagnosis(many));
    for (std::uint8_t health : {std::uint8_t(0), std::uint8_t(4)})
        EXPECT_FALSE(decodeDiagnosis(encodeMessage(Diagnosis{1, {{2, health, 0.0f, 0, 0}}}, 1))) << int(health);
    EXPECT_FALSE(decodeDiagnosis(encodeMessage(Diagnosis{1, {{0, 1, 0.0f, 0, 0}}}, 1)));
    EXPECT_FALSE(decodeDiagnosis(encodeMessage(Diagnosis{1, {{2, 1, std::numeric_limits<float>::infinity(), 0, 0}}}, 1)));
    EXPECT_FALSE(decodeTelemetry(f));
}

TEST(Messages, Sha256Hex)
{
    Sha256 d{};
    d[0] = 0xAB;
    d[31] = 0x01;
    const std::string hex = toHex(d);
    EXPECT_EQ(hex.substr(0, 2), "ab");
    EXPECT_EQ(sha256FromHex(hex), d);
    EXPECT_FALSE(sha256FromHex("xyz"));
}

// The one table of message traits (messagetraits.h): every code this
// version knows is in it once, under its protocol name, and what it says
// fits the protocol's rules.
TEST(MessageTraits, OneEntryPerKnownTypeWithTheProtocolsRules)
{
    std::set<std::string> names;
    int known = 0;
    for (int code = 0; code < 256; ++code) {
        const MessageTraits *t = messageTraits(static_cast<std::uint8_t>(code));
        EXPECT_EQ(isKnownMessageType(static_cast<std::uint8_t>(code)), t != nullptr) << code;
        if (!t) {
            EXPECT_STREQ(messageTypeName(static_cast<MessageType>(code)), "unknown");
            continue;
        }
        ++known;
        EXPECT_EQ(static_cast<int>(t->type), code);
        EXPECT_STREQ(messageTypeName(t->type), t->name);
        EXPECT_TRUE(names.insert(t->name).second) << t->name;
        EXPECT_EQ(LinkGuard::needsSignature(t->type), t->signedWhenPaired) << t->name;
        if (t->sender == MessageSender::Robot) { // what the robot sends needs no studio's say
            EXPECT_FALSE(t->signedWhenPaired || t->request || t->controllerOnly) << t->name;
        }
        if (t->controllerOnly) { // only a paired client can be the controller
            EXPECT_TRUE(t->signedWhenPaired) << t->name;
        }
    }
    EXPECT_EQ(known, static_cast<int>(std::size(kMessageTraits)));
    EXPECT_EQ(known, 20);
    // Anyone can always stop the robot and see it.
    for (MessageType open : {MessageType::EmergencyStop, MessageType::HelloRequest, MessageType::TelemetryRequest})
        EXPECT_FALSE(LinkGuard::needsSignature(open)) << messageTypeName(open);
    EXPECT_STREQ(messageTypeName(MessageType::UploadChunk), "upload-chunk");
    // A reset moves the body: signed, answered, the controller's alone.
    const MessageTraits *reset = messageTraits(0x24);
    ASSERT_NE(reset, nullptr);
    EXPECT_STREQ(reset->name, "reset-request");
    EXPECT_TRUE(reset->signedWhenPaired && reset->request && reset->controllerOnly);
    EXPECT_EQ(nackReasonName(NackReason::ResetRefused), "reset refused");
}
