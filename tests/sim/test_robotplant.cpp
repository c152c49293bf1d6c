// SPDX-License-Identifier: GPL-3.0-or-later
// The ODE robot plant (SteppingSession) against a trace recorded from the
// stepping session before robot plants existed, and the servo effects a
// robot profile wraps around any plant, each measured in what it reports.
#include "sim/servoeffectplant.h"
#include "sim/steppingsession.h"

#include "../support/simtestsupport.h"

#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

namespace loco {
namespace {

using test::robot;

// tests/data/robot-plant/ode-trace.txt: for snake5, quadruped and cross,
// 400 steps of the default SimConfig under these targets, with modules 2
// stuck at 0.3 and 3 limp from step 200; per step the hinge angles, every
// 25th step also the module centres, as hexadecimal doubles. Recorded with
// the SteppingSession of release 0.1 (before RobotPlant), so a change in
// any bit of the default robot shows here.
std::vector<double> traceTargets(int step, int modules)
{
    std::vector<double> targets;
    const double t = step * 0.01;
    for (int i = 0; i < modules; ++i)
        targets.push_back(0.8 * std::sin(2 * M_PI * 0.7 * t + 1.1 * i));
    return targets;
}

std::string hex(double v)
{
    char text[40];
    std::snprintf(text, sizeof text, "%a", v);
    return text;
}

// The trace line of one step of `plant`, as the recorder wrote it.
std::string traceLine(int step, const RobotPlant &plant, const OdeWorld &world)
{
    std::string line = std::to_string(step);
    for (double a : plant.angles())
        line += " " + hex(a);
    for (int i = 0; i < plant.moduleCount() && step % 25 == 24; ++i) {
        const Eigen::Vector3d c = world.moduleCentre(i);
        line += " " + hex(c.x()) + " " + hex(c.y()) + " " + hex(c.z());
    }
    return line;
}

std::vector<std::string> recordedTrace(const std::string &name)
{
    std::ifstream in(std::string(LOCO_SOURCE_DIR) + "/tests/data/robot-plant/ode-trace.txt");
    std::vector<std::string> lines;
    std::string line;
    bool mine = false;
    while (std::getline(in, line)) {
        if (line.rfind("robot ", 0) == 0) {
            mine = line == "robot " + name;
            continue;
        }
        if (mine)
            lines.push_back(line);
    }
    return lines;
}

// Runs the trace's inputs through `plant` (a SteppingSession, maybe
// wrapped) and compares every line; `world` is the session's.
void expectTrace(const std::string &name, RobotPlant &plant, const SteppingSession &session)
{
    const std::vector<std::string> expected = recordedTrace(name);
    ASSERT_EQ(expected.size(), 400u) << name;
    const int m = plant.moduleCount();
    for (int s = 0; s < 400; ++s) {
        if (s == 200)
            plant.setFailures(*FailureScenario::parse("2:stuck=0.3,3:limp", m));
        plant.step(traceTargets(s, m));
        ASSERT_EQ(traceLine(s, plant, session.world()), expected[static_cast<std::size_t>(s)])
            << name << " step " << s;
    }
}

TEST(OdePlant, ReproducesTheRecordedSteppingSessionBitForBit)
{
    for (const char *name : {"snake5", "quadruped", "cross"}) {
        SteppingSession session(robot(name), SimConfig{});
        expectTrace(name, session, session);
    }
}

TEST(OdePlant, ScalesOfOneAndNoServoEffectsChangeNoBit)
{
    for (const char *name : {"snake5", "quadruped"}) {
        const Organism organism = robot(name);
        const auto m = static_cast<std::size_t>(organism.moduleCount());
        ModuleScales ones{std::vector<double>(m, 1.0), std::vector<double>(m, 1.0), std::vector<double>(m, 1.0)};
        auto session = std::make_unique<SteppingSession>(organism, SimConfig{}, FailureScenario{}, ones);
        const SteppingSession &inner = *session;
        ServoEffectPlant plant(std::move(session), ServoEffects{});
        expectTrace(name, plant, inner);
    }
}

TEST(OdePlant, ReportsRatesPoseAndResetsToRest)
{
    SteppingSession plant(robot("snake5"), SimConfig{});
    const PlantPose rest = plant.pose();
    EXPECT_NEAR(rest.x, 0.2, 1e-12); // five modules at x = 0 .. 0.4
    EXPECT_NEAR(rest.y, 0.0, 1e-12);
    EXPECT_EQ(rest.heading, 0.0);
    for (int s = 0; s < 100; ++s)
        plant.step(std::vector<double>(5, 0.5));
    EXPECT_GT(plant.angles()[0], 0.4);
    // Still moving at 1 s? Only slowly: the rate is that of the last step.
    double largestRate = 0;
    for (double r : plant.rates())
        largestRate = std::max(largestRate, std::fabs(r));
    EXPECT_LT(largestRate, 1.0);
    plant.reset();
    for (double a : plant.angles())
        EXPECT_EQ(a, 0.0);
    EXPECT_NEAR(plant.pose().x, rest.x, 1e-12);
}

// --- servo effects, each on the ODE plant -----------------------------------

std::unique_ptr<ServoEffectPlant> snakeWith(const ServoEffects &effects, const ModuleScales &scales = {})
{
    return std::make_unique<ServoEffectPlant>(
        std::make_unique<SteppingSession>(robot("snake5"), SimConfig{}, FailureScenario{}, scales), effects);
}

// The first step at which module 1's reported angle passes `level` after a
// step command to 0.5 rad.
int stepReaching(RobotPlant &plant, double level)
{
    for (int s = 0; s < 300; ++s) {
        plant.step(std::vector<double>(5, 0.5));
        if (plant.angles()[0] >= level)
            return s;
    }
    return -1;
}

TEST(ServoEffects, LatencyDelaysTheMotionByTheLatency)
{
    const int prompt = stepReaching(*snakeWith({}), 0.25);
    ServoEffects late;
    late.latencyMs = 120;
    auto plant = snakeWith(late);
    EXPECT_EQ(plant->delaySteps(), 12);
    const int delayed = stepReaching(*plant, 0.25);
    ASSERT_GT(prompt, 0);
    EXPECT_NEAR(delayed - prompt, 12, 1) << "120 ms at dt = 10 ms";
}

TEST(ServoEffects, DeadbandHoldsSmallCommandsAndStopsShortOfLargeOnes)
{
    ServoEffects effects;
    effects.deadbandRad = 0.05;
    auto held = snakeWith(effects);
    for (int s = 0; s < 200; ++s)
        held->step(std::vector<double>(5, 0.04));
    auto free = snakeWith({});
    for (int s = 0; s < 200; ++s)
        free->step(std::vector<double>(5, 0.04));
    EXPECT_NEAR(free->angles()[2], 0.04, 0.005) << "without a deadband the hinge goes there";
    EXPECT_LT(std::fabs(held->angles()[2]), 0.01) << "a 0.04 rad command inside a 0.05 rad deadband";
    for (int s = 0; s < 200; ++s)
        held->step(std::vector<double>(5, 0.4));
    EXPECT_GT(held->angles()[2], 0.4 - 0.05 - 0.01);
    EXPECT_LT(held->angles()[2], 0.4 - 0.02) << "it stops once inside the band";
}

TEST(ServoEffects, BacklashLosesHalfThePlayAtEveryReversal)
{
    // A slow sine of amplitude 0.4 rad (0.1 Hz: the servo keeps up): the
    // output's swing is the motor's less the play (half of it at each end).
    auto swing = [](RobotPlant &plant) {
        double low = 1, high = -1;
        for (int s = 0; s < 2000; ++s) {
            plant.step(std::vector<double>(5, 0.4 * std::sin(2 * std::numbers::pi * 0.1 * s * 0.01)));
            if (s >= 1000) {
                low = std::min(low, plant.angles()[2]);
                high = std::max(high, plant.angles()[2]);
            }
        }
        return high - low;
    };
    ServoEffects effects;
    effects.backlashRad = 0.2;
    auto free = snakeWith({});
    auto loose = snakeWith(effects);
    const double freeSwing = swing(*free), looseSwing = swing(*loose);
    EXPECT_NEAR(freeSwing, 0.8, 0.03);
    EXPECT_NEAR(freeSwing - looseSwing, 0.2, 0.02) << freeSwing << " vs " << looseSwing;
}

TEST(ServoEffects, NoiseHasTheStatedDeviationAndTheSeedFixesIt)
{
    ServoEffects effects;
    effects.angleNoiseRad = 0.01;
    effects.seed = 7;
    auto noisy = snakeWith(effects);
    auto twin = snakeWith(effects);
    effects.seed = 8;
    auto other = snakeWith(effects);
    double sum = 0, sumSquares = 0;
    int n = 0;
    bool differs = false;
    for (int s = 0; s < 2000; ++s) {
        const std::vector<double> targets(5, 0.3 * std::sin(0.01 * s));
        noisy->step(targets);
        twin->step(targets);
        other->step(targets);
        for (int i = 0; i < 5; ++i) {
            const double e = noisy->angles()[i] - noisy->inner().angles()[i];
            sum += e;
            sumSquares += e * e;
            ++n;
            EXPECT_EQ(noisy->angles()[i], twin->angles()[i]);
            differs = differs || other->angles()[i] != noisy->angles()[i];
        }
    }
    const double mean = sum / n, sd = std::sqrt(sumSquares / n - mean * mean);
    EXPECT_NEAR(sd, 0.01, 0.0005) << n << " samples";
    EXPECT_NEAR(mean, 0.0, 0.0005);
    EXPECT_TRUE(differs) << "another seed, other noise";
}

TEST(ServoEffects, EncoderReportsWholeStepsOfTheTrueAngle)
{
    ServoEffects effects;
    effects.encoderStepRad = 0.02;
    auto plant = snakeWith(effects);
    for (int s = 0; s < 150; ++s) {
        plant->step(std::vector<double>(5, 0.3 * std::sin(0.05 * s)));
        for (int i = 0; i < 5; ++i) {
            const double reported = plant->angles()[i], truth = plant->inner().angles()[i];
            EXPECT_NEAR(reported / 0.02, std::round(reported / 0.02), 1e-9);
            EXPECT_LE(std::fabs(reported - truth), 0.01 + 1e-12);
        }
    }
}

// --- per-module scales ------------------------------------------------------

TEST(ModuleScalesOde, GainTorqueAndMassActOnTheirModuleOnly)
{
    const Organism snake = robot("snake5");
    auto rise = [&](const ModuleScales &scales, int module) {
        SteppingSession plant(snake, SimConfig{}, FailureScenario{}, scales);
        for (int s = 0; s < 10; ++s)
            plant.step(std::vector<double>(5, 0.5));
        return plant.angles()[static_cast<std::size_t>(module)];
    };
    ModuleScales slow;
    slow.gain = {1, 1, 0.4, 1, 1};
    EXPECT_LT(rise(slow, 2), 0.8 * rise({}, 2)) << "module 3's gain × 0.4";
    EXPECT_NEAR(rise(slow, 0), rise({}, 0), 0.005) << "module 1 keeps its own gain (its body feels module 3 a little)";

    // The middle module of a snake lying flat lifts its head against the
    // modules beyond it: a tenth of its torque cannot.
    ModuleScales weak;
    weak.torque = {1, 0.05, 1, 1, 1};
    SteppingSession weakPlant(snake, SimConfig{}, FailureScenario{}, weak);
    SteppingSession strongPlant(snake, SimConfig{});
    for (int s = 0; s < 150; ++s) {
        weakPlant.step(std::vector<double>{0, 1.0, 0, 0, 0});
        strongPlant.step(std::vector<double>{0, 1.0, 0, 0, 0});
    }
    EXPECT_GT(strongPlant.angles()[1], 0.9);
    EXPECT_LT(weakPlant.angles()[1], 0.5);

    ModuleScales heavy;
    heavy.mass = {1, 1, 3, 1, 1};
    SteppingSession heavyPlant(snake, SimConfig{}, FailureScenario{}, heavy);
    double total = 0;
    for (dBodyID body : heavyPlant.world().bodies()) {
        dMass mass;
        dBodyGetMass(body, &mass);
        total += mass.mass;
    }
    EXPECT_NEAR(total, 4 * 1.0 + 3.0, 1e-12);
}

} // namespace
} // namespace loco
