// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's side of gait libraries without sockets: a bundle committed
// like a gait, the switch by the robot's diagnosis reported to every
// telemetry subscriber, set-adaptation, and a detached run that survives
// its studio leaving.
#include "hardware/librarybundle.h"
#include "librarytestsupport.h"
#include "hardware/robotsession.h"
#include "hardware/uploadassembler.h"

#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace loco;
using namespace loco::librarytest;

namespace {

GaitLibrary library(const Organism &o)
{
    GaitLibrary lib;
    lib.organismName = o.name();
    lib.organismHash = o.contentHash();
    lib.moduleCount = o.moduleCount();
    lib.entries.push_back({FailureScenario{}, sine(o, 0.4, 0.5, 0.7), {}, {}});
    lib.entries.push_back({scenario("3:stuck=0"), sine(o, 0.3, 0.4, 2.0), {}, {}});
    lib.robust = sine(o, 0.35, 0.45, 1.5);
    return lib;
}

DecodeEvent ok(Frame f)
{
    DecodeEvent e;
    e.ok = true;
    e.frame = std::move(f);
    return e;
}

struct Harness
{
    explicit Harness(const char *name, std::optional<LinkKey> key = std::nullopt)
        : organism(robot(name)), session([&] {
              RobotIdentity id;
              id.organism = organism;
              id.heartbeatTimeoutMs = 300;
              id.key = key;
              return id;
          }())
    {
        session.peerConnected(1);
        session.peerConnected(2); // a second studio that only watches
    }
    Frame sendOne(Frame f, int peer = 1)
    {
        auto r = session.handle(peer, ok(std::move(f)), now);
        EXPECT_EQ(r.size(), 1u);
        return r.empty() ? Frame{} : r.front();
    }
    bool acked(Frame f, int peer = 1) { return decodeAck(sendOne(std::move(f), peer)).has_value(); }
    Frame upload(const std::vector<std::uint8_t> &bytes)
    {
        const Sha256 sha = sha256Of(bytes);
        EXPECT_TRUE(acked(encodeMessage(UploadBegin{std::uint32_t(bytes.size()), sha}, seq++)));
        for (std::size_t off = 0; off < bytes.size(); off += protocol::kMaxChunk) {
            const std::size_t n = std::min(protocol::kMaxChunk, bytes.size() - off);
            EXPECT_TRUE(acked(encodeMessage(
                UploadChunk{std::uint32_t(off), std::vector<std::uint8_t>(bytes.begin() + std::ptrdiff_t(off),
                                                                          bytes.begin() + std::ptrdiff_t(off + n))},
                seq++)));
        }
        return sendOne(encodeMessage(UploadCommit{sha}, seq++));
    }
    // Runs `seconds` of control periods with `diagnosed` as the robot's diagnosis.
    void run(double seconds, const FailureScenario &diagnosed = {}, double dt = 0.01)
    {
        for (int k = 0; k < int(std::lround(seconds / dt)); ++k) {
            now += std::uint64_t(dt * 1e6);
            session.adaptTo(now, diagnosed);
            session.control(now, dt, angles());
        }
    }
    std::vector<double> angles() const { return std::vector<double>(std::size_t(organism.moduleCount()), 0.0); }
    std::vector<GaitSwitched> switchFrames(int peer)
    {
        std::vector<GaitSwitched> out;
        for (const auto &[to, f] : session.telemetryDue(now))
            if (to == peer)
                if (auto g = decodeGaitSwitched(f))
                    out.push_back(*g);
        return out;
    }

    Organism organism;
    RobotSession session;
    std::uint64_t now = 1000000;
    std::uint32_t seq = 1;
};

} // namespace

TEST(RobotSessionLibrary, CommitsABundleAndPlaysItsHealthyEntry)
{
    Harness h("snake5");
    const GaitLibrary lib = library(h.organism);
    const auto bytes = encodeLibraryBundle(lib, std::nullopt);
    ASSERT_TRUE(decodeAck(h.upload(bytes)));
    ASSERT_NE(h.session.library(), nullptr);
    EXPECT_EQ(h.session.gait()->parameters, lib.entries[0].gait.parameters);
    EXPECT_EQ(h.session.gaitHash(), toHex(sha256Of(bytes)));

    // A plain gait afterwards replaces the library.
    const std::string json = gaitToJson(sine(h.organism, 0.2, 0.3, 0.1));
    ASSERT_TRUE(decodeAck(h.upload(std::vector<std::uint8_t>(json.begin(), json.end()))));
    EXPECT_EQ(h.session.library(), nullptr);
}

TEST(RobotSessionLibrary, APairedRobotRefusesAnUnsignedBundleWithItsReason)
{
    const LinkKey key = LinkKey::generate();
    Harness h("snake5", key);
    // Only the frames are signed here (the robot checks them first), not the bundle.
    const auto hello = decodeHello(h.sendOne(encodeMessage(HelloRequest{9, "test"}, h.seq++)));
    ASSERT_TRUE(hello);
    std::uint64_t counter = 0;
    const auto sign = [&](Frame f) {
        key.sign(f, hello->sessionNonce, ++counter);
        return f;
    };
    for (const auto &[bundleKey, reason] :
         {std::pair{std::optional<LinkKey>{}, NackReason::SignatureRequired},
          std::pair{std::optional<LinkKey>{LinkKey::generate()}, NackReason::BadSignature}}) {
        const auto bytes = encodeLibraryBundle(library(h.organism), bundleKey);
        const Sha256 sha = sha256Of(bytes);
        ASSERT_TRUE(h.acked(sign(encodeMessage(UploadBegin{std::uint32_t(bytes.size()), sha}, h.seq++))));
        for (std::size_t off = 0; off < bytes.size(); off += protocol::kMaxChunk) {
            const std::size_t n = std::min(protocol::kMaxChunk, bytes.size() - off);
            ASSERT_TRUE(h.acked(sign(encodeMessage(
                UploadChunk{std::uint32_t(off), std::vector<std::uint8_t>(bytes.begin() + std::ptrdiff_t(off),
                                                                          bytes.begin() + std::ptrdiff_t(off + n))},
                h.seq++))));
        }
        const auto nack = decodeNack(h.sendOne(sign(encodeMessage(UploadCommit{sha}, h.seq++))));
        ASSERT_TRUE(nack);
        EXPECT_EQ(nack->reason, reason);
        EXPECT_EQ(h.session.library(), nullptr);
    }
}

TEST(RobotSessionLibrary, SwitchesByItsDiagnosisAndTellsEveryTelemetrySubscriber)
{
    Harness h("snake5");
    const GaitLibrary lib = library(h.organism);
    ASSERT_TRUE(decodeAck(h.upload(encodeLibraryBundle(lib, std::nullopt))));
    ASSERT_TRUE(h.acked(encodeMessage(TelemetryRequest{10}, h.seq++), 2)); // the watcher subscribes
    EXPECT_TRUE(h.session.adapting()); // by default: a robot alone adapts too
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0, true}, h.seq++)));
    h.run(2.0);
    EXPECT_TRUE(h.switchFrames(2).empty());
    h.run(0.5, scenario("3:stuck=0.01"));
    const auto seen = h.switchFrames(2);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].choice, SwitchChoice::Entry);
    EXPECT_EQ(seen[0].entryIndex, 1);
    EXPECT_EQ(seen[0].robotTimeUs, 1000000u + 2010000u); // the first period that diagnosed it
    EXPECT_TRUE(h.switchFrames(1).empty()); // peer 1 asked for no telemetry
    EXPECT_EQ(h.session.library()->current().parameters, lib.entries[1].gait.parameters);

    // Another failure the library has no entry for: the robust gait, said so.
    h.run(0.5, scenario("3:stuck=0.01,5:limp"));
    auto robust = h.switchFrames(2);
    ASSERT_EQ(robust.size(), 1u);
    EXPECT_EQ(robust[0].choice, SwitchChoice::Robust);
    EXPECT_NE(robust[0].note.find("no library gait"), std::string::npos) << robust[0].note;

    // Adaptation off: the robot keeps what it plays.
    ASSERT_TRUE(h.acked(encodeMessage(SetAdaptation{false}, h.seq++)));
    h.run(0.5, FailureScenario{});
    EXPECT_TRUE(h.switchFrames(2).empty());
    EXPECT_EQ(h.session.library()->current().parameters, lib.robust->parameters);
    // Only the controller changes it.
    const auto refused = decodeNack(h.sendOne(encodeMessage(SetAdaptation{true}, 50), 2));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::Controlled);
}

TEST(RobotSessionLibrary, ADetachedRunOutlivesItsStudioAnOrdinaryOneStops)
{
    for (const bool detached : {false, true}) {
        Harness h("snake5");
        ASSERT_TRUE(decodeAck(h.upload(encodeLibraryBundle(library(h.organism), std::nullopt))));
        ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0, detached}, h.seq++)));
        h.run(0.2); // within the heartbeat timeout: the link, not the watchdog, ends an ordinary run
        h.session.peerDisconnected(1, h.now);
        h.run(2.0, scenario("3:stuck=0")); // well past the heartbeat timeout
        if (!detached) {
            EXPECT_EQ(h.session.stopReason(), StopReason::LinkLost);
            EXPECT_TRUE(h.session.switches().empty());
            continue;
        }
        EXPECT_EQ(h.session.state(), RobotState::Running);
        ASSERT_EQ(h.session.switches().size(), 1u);
        EXPECT_EQ(h.session.switches()[0].choice, SwitchChoice::Entry);
        // Nobody controls it now: another studio may stop it.
        EXPECT_TRUE(h.acked(encodeEmpty(MessageType::Stop, 60), 2));
        EXPECT_EQ(h.session.stopReason(), StopReason::Command);
    }
    // A stream depends on its studio: it cannot run detached.
    Harness h("snake5");
    ASSERT_TRUE(decodeAck(h.upload(encodeLibraryBundle(library(h.organism), std::nullopt))));
    const auto nack = decodeNack(h.sendOne(encodeMessage(Start{StartMode::Streaming, 0, 20000, true}, h.seq++)));
    ASSERT_TRUE(nack);
    EXPECT_EQ(nack->reason, NackReason::ModeUnsupported);
}
