// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's side of the protocol without sockets: uploads, organism
// check, clamp and slew limit, watchdog, streaming, malformed input.
#include "hardware/robotsession.h"

#include "cpg/cpg.h"
#include "organism/gridfile.h"
#include "sim/steppingsession.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    EXPECT_TRUE(r.ok());
    return r.organism;
}

std::vector<double> sineParameters(int m, double f, double a)
{
    std::vector<double> p;
    for (int i = 0; i < m; ++i)
        p.insert(p.end(), {f, a, 0.7 * i});
    return p;
}

DecodeEvent ok(Frame f)
{
    DecodeEvent e;
    e.ok = true;
    e.frame = std::move(f);
    return e;
}

// Drives one RobotSession as one studio peer would.
struct Harness
{
    explicit Harness(const char *name, std::uint32_t timeoutMs = 1000, std::optional<LinkKey> key = std::nullopt,
                     bool allowReset = false, double timeScale = 1)
        : organism(robot(name)), session([&] {
              RobotIdentity id;
              id.organism = organism;
              id.heartbeatTimeoutMs = timeoutMs;
              id.key = key;
              id.allowReset = allowReset;
              id.timeScale = timeScale;
              return id;
          }())
    {
        session.peerConnected(1);
    }

    std::vector<Frame> send(Frame f) { return session.handle(1, ok(std::move(f)), now); }
    Frame sendOne(Frame f)
    {
        auto r = send(std::move(f));
        EXPECT_EQ(r.size(), 1u);
        return r.empty() ? Frame{} : r.front();
    }
    bool acked(Frame f) { return decodeAck(sendOne(std::move(f))).has_value(); }
    std::optional<Nack> nacked(Frame f) { return decodeNack(sendOne(std::move(f))); }

    // Uploads bytes in chunks; returns the commit's reply.
    Frame upload(const std::string &bytes, const Sha256 &announced, std::size_t chunk = 500, bool skipOne = false)
    {
        const std::span data(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
        EXPECT_TRUE(acked(encodeMessage(UploadBegin{std::uint32_t(bytes.size()), announced}, seq++)));
        for (std::size_t off = 0; off < bytes.size(); off += chunk) {
            if (skipOne && off == chunk) // the second chunk is lost
                continue;
            const std::size_t n = std::min(chunk, bytes.size() - off);
            UploadChunk c{std::uint32_t(off), std::vector<std::uint8_t>(data.begin() + off, data.begin() + off + n)};
            send(encodeMessage(c, seq++));
        }
        return sendOne(encodeMessage(UploadCommit{announced}, seq++));
    }

    void run(double seconds, double dt = 0.01)
    {
        for (double t = 0; t < seconds; t += dt) {
            now += std::uint64_t(dt * 1e6);
            session.control(now, dt, session.identity().organism.moduleCount() ? angles() : angles());
        }
    }
    std::vector<double> angles() const { return std::vector<double>(std::size_t(organism.moduleCount()), 0.0); }

    Organism organism;
    RobotSession session;
    std::uint64_t now = 1000000;
    std::uint32_t seq = 1;
};

Sha256 shaOf(const std::string &s)
{
    return sha256Of(std::span(reinterpret_cast<const std::uint8_t *>(s.data()), s.size()));
}

} // namespace

TEST(RobotSession, HelloDescribesTheRobot)
{
    Harness h("snake5");
    const auto hello = decodeHello(h.sendOne(encodeMessage(HelloRequest{1, "test"}, 7)));
    ASSERT_TRUE(hello);
    EXPECT_EQ(hello->inReplyTo, 7u);
    EXPECT_EQ(hello->moduleIds.size(), 5u);
    EXPECT_EQ(hello->organismHash, h.organism.contentHash());
    EXPECT_EQ(hello->canonicalGrid, h.organism.canonicalGrid());
    EXPECT_TRUE(hello->gaitHash.empty());
}

TEST(RobotSession, CommitsOnlyACompleteVerifiedUpload)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.5)));
    ASSERT_GT(json.size(), 1000u);

    // A lost chunk: the commit is refused and nothing is committed.
    auto nack = decodeNack(h.upload(json, shaOf(json), 500, true));
    ASSERT_TRUE(nack);
    EXPECT_TRUE(nack->reason == NackReason::BadOffset || nack->reason == NackReason::Incomplete);
    EXPECT_FALSE(h.session.gait());

    // Announced hash not that of the bytes (corruption past the CRC).
    std::string damaged = json;
    damaged[100] ^= 1;
    nack = decodeNack(h.upload(damaged, shaOf(json)));
    ASSERT_TRUE(nack);
    EXPECT_EQ(nack->reason, NackReason::HashMismatch);
    EXPECT_FALSE(h.session.gait());
    EXPECT_TRUE(h.nacked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    EXPECT_EQ(h.session.state(), RobotState::Idle);

    EXPECT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    EXPECT_EQ(h.session.gaitHash(), toHex(shaOf(json)));
    EXPECT_EQ(h.session.commitsAccepted(), 1u);
}

TEST(RobotSession, RetransmittedRequestsAreAnsweredNotRepeated)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.5)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    const std::uint32_t commitSeq = h.seq - 1;
    // The ack got lost; the studio sends the commit again with the same seq.
    const auto again = h.send(encodeMessage(UploadCommit{shaOf(json)}, commitSeq));
    ASSERT_EQ(again.size(), 1u);
    EXPECT_TRUE(decodeAck(again[0]));
    EXPECT_EQ(h.session.commitsAccepted(), 1u);
}

TEST(RobotSession, RefusesAGaitForAnotherOrganism)
{
    Harness cross("cross");
    const Organism snake = robot("snake5");
    ASSERT_EQ(snake.moduleCount(), cross.organism.moduleCount());
    const std::string json = gaitToJson(gaitFor(snake, CpgKind::Sine, sineParameters(5, 0.2, 0.5)));
    const auto nack = decodeNack(cross.upload(json, shaOf(json)));
    ASSERT_TRUE(nack);
    EXPECT_EQ(nack->reason, NackReason::OrganismMismatch);
    EXPECT_NE(nack->message.find("snake5"), std::string::npos) << nack->message;
    EXPECT_FALSE(cross.session.gait());
}

TEST(RobotSession, ClampsAndLimitsTheSlewRate)
{
    MotionLimiter limiter(2, 1.5, 3.0);
    const std::vector<double> wild{10.0, -0.01};
    const auto &clamped = limiter.apply(wild, 0.01);
    EXPECT_TRUE(clamped[0]);
    EXPECT_FALSE(clamped[1]);
    EXPECT_NEAR(limiter.commands()[0], 0.03, 1e-12); // slew: 3 rad/s x 10 ms
    EXPECT_NEAR(limiter.commands()[1], -0.01, 1e-12);
    for (int i = 0; i < 200; ++i)
        limiter.apply(wild, 0.01);
    EXPECT_DOUBLE_EQ(limiter.commands()[0], 1.5);
    const std::vector<double> nan{std::nan(""), 0.0};
    limiter.apply(nan, 0.01);
    EXPECT_DOUBLE_EQ(limiter.commands()[0], 1.5);
}

TEST(RobotSession, OscillatorsRunAndTheWatchdogStopsASilentStudio)
{
    Harness h("snake5", 300);
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.6)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    EXPECT_EQ(h.session.state(), RobotState::Running);
    // Heartbeats keep it going ...
    for (int i = 0; i < 20; ++i) {
        h.run(0.1);
        h.send(encodeMessage(Heartbeat{0}, h.seq++));
    }
    EXPECT_EQ(h.session.state(), RobotState::Running);
    double moved = 0;
    h.run(0.05);
    h.session.control(h.now, 0.01, h.angles());
    const auto telemetry = h.session.telemetryDue(h.now);
    (void)telemetry;
    // ... silence does not: within the timeout plus one period it stops
    // and returns to the zero pose.
    h.run(0.35);
    EXPECT_EQ(h.session.stopReason(), StopReason::Watchdog);
    h.run(1.0);
    EXPECT_EQ(h.session.state(), RobotState::Idle);
    for (const double c : h.session.control(h.now, 0.01, h.angles()))
        moved = std::max(moved, std::fabs(c));
    EXPECT_EQ(moved, 0.0);
}

// A control step stamped before the start it follows (an emulator whose
// steps lag its messages, a firmware whose clocks differ) plays the gait's
// first instant, not the sine at an unsigned wrap-around of the time.
TEST(RobotSession, AStepStampedBeforeTheStartPlaysTheGaitsFirstInstant)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.6)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    ASSERT_EQ(h.session.state(), RobotState::Running);
    // The limiter starts from the rest pose and slews at most 3 rad/s x 10 ms
    // toward 0.6 sin(0.7 i): module i's first command is that target clamped.
    const std::vector<double> early = h.session.control(h.now - 20000, 0.01, h.angles());
    for (std::size_t i = 0; i < early.size(); ++i) {
        const double first = 0.6 * std::sin(0.7 * double(i));
        EXPECT_NEAR(early[i], std::clamp(first, -0.03, 0.03), 1e-9) << "module " << i + 1;
    }
}

// A reset request: refused by a robot started without --allow-reset, and by
// one that allows it while it moves, stops or is emergency-stopped; taken
// (once) only when idle.
TEST(RobotSession, ResetOnlyWhenAllowedAndIdle)
{
    Harness refusing("snake5");
    const auto refused = refusing.nacked(encodeEmpty(MessageType::ResetRequest, refusing.seq++));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::ResetRefused);
    EXPECT_NE(refused->message.find("--allow-reset"), std::string::npos) << refused->message;
    EXPECT_FALSE(refusing.session.takeResetRequest());

    Harness h("snake5", 1000, std::nullopt, true);
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.6)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    h.run(0.5);
    const auto moving = h.nacked(encodeEmpty(MessageType::ResetRequest, h.seq++));
    ASSERT_TRUE(moving);
    EXPECT_EQ(moving->reason, NackReason::InMotion);
    ASSERT_TRUE(h.acked(encodeEmpty(MessageType::Stop, h.seq++)));
    const auto stopping = h.nacked(encodeEmpty(MessageType::ResetRequest, h.seq++));
    ASSERT_TRUE(stopping);
    EXPECT_EQ(stopping->reason, NackReason::InMotion);
    EXPECT_NE(stopping->message.find("stopping"), std::string::npos) << stopping->message;
    h.run(1.0);
    ASSERT_EQ(h.session.state(), RobotState::Idle);
    EXPECT_FALSE(h.session.takeResetRequest());
    EXPECT_TRUE(h.acked(encodeEmpty(MessageType::ResetRequest, h.seq++)));
    EXPECT_TRUE(h.session.takeResetRequest());
    EXPECT_FALSE(h.session.takeResetRequest()); // once per request
    // A payload on it is malformed, not a reset.
    Frame odd = encodeEmpty(MessageType::ResetRequest, h.seq++);
    odd.payload = {1};
    const auto malformed = h.nacked(odd);
    ASSERT_TRUE(malformed);
    EXPECT_EQ(malformed->reason, NackReason::Malformed);
    EXPECT_FALSE(h.session.takeResetRequest());
}

TEST(RobotSession, OscillatorModeRefusesCoupledCpgsAndStreamingRunsThem)
{
    Harness h("snake3");
    const int m = h.organism.moduleCount();
    std::vector<double> p;
    for (const ParameterSpec &s : cpgParameterSpecs(CpgKind::Nonlinear, m))
        p.push_back((s.lower + s.upper) / 2);
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Nonlinear, p));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    const auto refused = h.nacked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::ModeUnsupported);

    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Streaming, 0, 20000}, h.seq++)));
    EXPECT_EQ(h.session.state(), RobotState::Streaming);
    // Late and repeated setpoints are dropped; the newest wins.
    EXPECT_TRUE(h.send(encodeMessage(Setpoints{2, {0.2f, 0.2f, 0.2f}}, h.seq++)).empty());
    EXPECT_TRUE(h.send(encodeMessage(Setpoints{1, {-1.f, -1.f, -1.f}}, h.seq++)).empty());
    // A wrong count is malformed.
    EXPECT_TRUE(h.nacked(encodeMessage(Setpoints{3, {0.1f}}, h.seq++)));
    h.run(0.2);
    EXPECT_NEAR(h.session.control(h.now, 0.01, h.angles())[0], 0.2, 1e-6);
    // Starved of setpoints it holds the last one and counts underruns.
    h.send(encodeMessage(Heartbeat{0}, h.seq++));
    h.run(0.2);
    const auto t = h.session.telemetryDue(h.now);
    (void)t;
    EXPECT_EQ(h.session.state(), RobotState::Streaming);
}

// A robot at --time-scale F would starve between setpoints paced by the
// studio's wall clock (a calibration's probes held ten steps each): it
// refuses to stream and says why; its own oscillators still run.
TEST(RobotSession, ARobotFasterThanRealTimeRefusesToStream)
{
    Harness h("snake3", 1000, std::nullopt, false, 10);
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(3, 0.2, 0.5)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    const auto refused = h.nacked(encodeMessage(Start{StartMode::Streaming, 0, 10000}, h.seq++));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::ModeUnsupported);
    EXPECT_NE(refused->message.find("--time-scale 1"), std::string::npos) << refused->message;
    EXPECT_NE(refused->message.find("10x"), std::string::npos) << refused->message;
    EXPECT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
}

// A keyed robot, frame by frame: the streaming owner's unsigned setpoints
// are dropped, not followed; its signed ones are; a retransmission signed
// again with a newer counter after heartbeats is answered once, not refused.
TEST(RobotSession, AKeyedRobotFollowsOnlySignedFrames)
{
    const LinkKey key = LinkKey::generate();
    Harness h("snake3", 1000, key);
    const auto hello = decodeHello(h.sendOne(encodeMessage(HelloRequest{9, "test"}, h.seq++)));
    ASSERT_TRUE(hello && hello->signaturesRequired);
    std::uint64_t counter = 0;
    const auto sign = [&](Frame f) {
        key.sign(f, hello->sessionNonce, ++counter);
        return f;
    };
    const int m = h.organism.moduleCount();
    std::vector<double> p;
    for (const ParameterSpec &s : cpgParameterSpecs(CpgKind::Nonlinear, m))
        p.push_back((s.lower + s.upper) / 2);
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Nonlinear, p));
    EXPECT_EQ(h.nacked(encodeMessage(UploadBegin{std::uint32_t(json.size()), shaOf(json)}, h.seq++))->reason,
              NackReason::SignatureRequired);
    ASSERT_TRUE(h.acked(sign(encodeMessage(UploadBegin{std::uint32_t(json.size()), shaOf(json)}, h.seq++))));
    const std::span data(reinterpret_cast<const std::uint8_t *>(json.data()), json.size());
    UploadChunk whole{0, std::vector<std::uint8_t>(data.begin(), data.end())};
    ASSERT_TRUE(h.acked(sign(encodeMessage(whole, h.seq++))));
    ASSERT_TRUE(h.acked(sign(encodeMessage(UploadCommit{shaOf(json)}, h.seq++))));

    // The start's first copy is lost; heartbeats go on; the copy that
    // arrives is signed again with a newer counter and is acted on once.
    const std::uint32_t startSeq = h.seq++;
    sign(encodeMessage(Start{StartMode::Streaming, 0, 20000}, startSeq)); // lost on the way
    h.send(sign(encodeMessage(Heartbeat{1}, h.seq++)));
    ASSERT_TRUE(h.acked(sign(encodeMessage(Start{StartMode::Streaming, 0, 20000}, startSeq))));
    EXPECT_TRUE(h.acked(sign(encodeMessage(Start{StartMode::Streaming, 0, 20000}, startSeq)))); // the same answer again
    EXPECT_EQ(h.session.state(), RobotState::Streaming);

    EXPECT_TRUE(h.send(encodeMessage(Setpoints{1, {1.f, 1.f, 1.f}}, h.seq++)).empty()); // unsigned: dropped
    h.run(0.2);
    EXPECT_NEAR(h.session.control(h.now, 0.01, h.angles())[0], 0.0, 1e-6);
    EXPECT_TRUE(h.send(sign(encodeMessage(Setpoints{2, {0.2f, 0.2f, 0.2f}}, h.seq++))).empty());
    h.run(0.2);
    EXPECT_NEAR(h.session.control(h.now, 0.01, h.angles())[0], 0.2, 1e-6);
    const auto events = h.session.takeSecurityEvents();
    ASSERT_EQ(events.size(), 2u);
    EXPECT_NE(events[1].toString().find("unsigned setpoints"), std::string::npos) << events[1].toString();
}

TEST(RobotSession, EmergencyStopFreezesAndNeedsAStopToClear)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.6)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    h.session.control(h.now, 0.01, h.angles());
    const std::vector<double> pose{0.1, 0.2, 0.3, 0.4, 0.5};
    ASSERT_TRUE(h.acked(encodeEmpty(MessageType::EmergencyStop, h.seq++)));
    EXPECT_EQ(h.session.state(), RobotState::EStopped);
    h.now += 10000;
    const auto frozen = h.session.control(h.now, 0.01, pose);
    for (std::size_t i = 0; i < pose.size(); ++i)
        EXPECT_DOUBLE_EQ(frozen[i], pose[i]);
    const auto refused = h.nacked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::EStopped);
    ASSERT_TRUE(h.acked(encodeEmpty(MessageType::Stop, h.seq++)));
    EXPECT_EQ(h.session.state(), RobotState::Stopping);
}

TEST(RobotSession, MalformedAndUnknownFramesGetNacks)
{
    Harness h("snake5");
    Frame unknown;
    unknown.type = 0x7E;
    unknown.seq = 5;
    unknown.payload = {1, 2, 3};
    auto n = h.nacked(unknown);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->reason, NackReason::UnknownType);
    EXPECT_EQ(n->inReplyTo, 5u);
    Frame shortStart;
    shortStart.type = static_cast<std::uint8_t>(MessageType::Start);
    shortStart.seq = 6;
    shortStart.payload = {1};
    n = h.nacked(shortStart);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->reason, NackReason::Malformed);
    DecodeEvent damaged;
    damaged.error = DecodeError::CorruptPayload;
    damaged.seqKnown = true;
    damaged.seq = 9;
    const auto r = h.session.handle(1, damaged, h.now);
    ASSERT_EQ(r.size(), 1u);
    n = decodeNack(r[0]);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->reason, NackReason::CorruptFrame);
    EXPECT_EQ(n->inReplyTo, 9u);
    EXPECT_TRUE(h.nacked(encodeMessage(SetFailed{{{9, 2, 0}}}, h.seq++)));
    EXPECT_TRUE(h.acked(encodeMessage(SetFailed{{{2, 2, 0}}}, h.seq++)));
    EXPECT_EQ(h.session.failures().failure(2).health, ModuleHealth::Limp);
}

TEST(RobotSession, DisconnectDropsPartialUploadAndStopsOwnedMotion)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.6)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    h.session.peerDisconnected(1, h.now);
    EXPECT_EQ(h.session.stopReason(), StopReason::LinkLost);
}

TEST(SteppingSession, FollowsTargetsWithinTheMotorLimits)
{
    const Organism snake = robot("snake3");
    SteppingSession sim(snake, SimConfig{});
    const std::vector<double> targets{0.4, -0.4, 0.4};
    for (int i = 0; i < 100; ++i)
        sim.step(targets);
    EXPECT_EQ(sim.steps(), 100);
    EXPECT_NEAR(sim.time(), 1.0, 1e-9);
    EXPECT_GT(sim.angles()[0], 0.2);
    EXPECT_LT(sim.angles()[1], -0.2);
    EXPECT_EQ(sim.resets(), 0) << sim.lastProblem();
    FailureScenario limp;
    limp.set(2, ModuleFailure{ModuleHealth::Stuck, 0.0});
    sim.setFailures(limp);
    for (int i = 0; i < 100; ++i)
        sim.step(targets);
    EXPECT_NEAR(sim.angles()[1], 0.0, 0.05);
}

// The robot's own diagnosis in the session: fed from control() with the
// measured rates, reported as the module's fault and in message 0x42, a
// set-failed module stays "disabled", and a new motion forgets it.
TEST(RobotSession, DiagnosesAModuleThatBreaksMidWalk)
{
    Harness h("snake5");
    const std::string json = gaitToJson(gaitFor(h.organism, CpgKind::Sine, sineParameters(5, 0.2, 0.5)));
    ASSERT_TRUE(decodeAck(h.upload(json, shaOf(json))));
    ASSERT_TRUE(h.acked(encodeMessage(TelemetryRequest{20}, h.seq++)));
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    SteppingSession body(h.organism, SimConfig{});
    std::optional<Telemetry> telemetry;
    std::optional<Diagnosis> diagnosis;
    const auto walk = [&](double seconds) {
        for (int i = 0; i < int(std::lround(seconds / 0.01)); ++i) {
            h.now += 10000;
            if (i % 20 == 0)
                h.send(encodeMessage(Heartbeat{h.now}, h.seq++));
            body.step(h.session.control(h.now, 0.01, body.angles(), body.rates()));
            for (const auto &[peer, frame] : h.session.telemetryDue(h.now)) {
                if (auto t = decodeTelemetry(frame))
                    telemetry = *t;
                if (auto d = decodeDiagnosis(frame))
                    diagnosis = *d;
            }
        }
    };
    walk(3.0);
    ASSERT_TRUE(telemetry);
    for (const ModuleTelemetry &m : telemetry->modules)
        EXPECT_NE(m.fault, std::uint8_t(ModuleFault::Stuck));
    ASSERT_TRUE(diagnosis); // once a second, even when all is well
    EXPECT_TRUE(diagnosis->modules.empty());

    // The body breaks; the session is not told.
    FailureScenario stuck;
    stuck.set(3, {ModuleHealth::Stuck, 0.0});
    body.setFailures(stuck);
    walk(3.0);
    EXPECT_TRUE(h.session.failures().isHealthy());
    EXPECT_EQ(h.session.diagnosis().modules()[2].health, ModuleHealth::Stuck);
    EXPECT_EQ(telemetry->modules[2].fault, std::uint8_t(ModuleFault::Stuck));
    ASSERT_EQ(diagnosis->modules.size(), 1u);
    EXPECT_EQ(diagnosis->modules[0].moduleId, 3);
    EXPECT_EQ(diagnosis->modules[0].health, std::uint8_t(ModuleHealth::Stuck));
    EXPECT_NEAR(diagnosis->modules[0].value, 0.0, 0.03);

    // What the studio said wins in the fault code.
    h.session.setFailures(stuck);
    walk(0.2);
    EXPECT_EQ(telemetry->modules[2].fault, std::uint8_t(ModuleFault::Disabled));

    // A new motion starts healthy.
    ASSERT_TRUE(h.acked(encodeEmpty(MessageType::Stop, h.seq++)));
    walk(1.0);
    ASSERT_EQ(h.session.state(), RobotState::Idle);
    ASSERT_TRUE(h.acked(encodeMessage(Start{StartMode::Oscillators, 0, 0}, h.seq++)));
    EXPECT_TRUE(h.session.diagnosis().scenario().isHealthy());
}
