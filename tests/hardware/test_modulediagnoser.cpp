// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's own failure diagnosis (docs/protocol.md, "Diagnosis") on
// recorded walks: the shipped reference gaits walked on the real plants
// (ODE and MuJoCo), a failure striking mid-walk, the diagnoser fed the
// control loop's commands, angles and rates only.
#include "hardware/modulediagnoser.h"
#include "hardware/walktrace.h"

#include "gait/gait.h"
#include "organism/gridfile.h"
#include "sim/servoeffectplant.h"
#include "sim/steppingsession.h"

#ifdef LOCO_HAVE_MUJOCO
#include "mujocoplant.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace loco {
namespace {

Organism robot(const std::string &name)
{
    const GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    EXPECT_TRUE(r.ok()) << name;
    return r.organism;
}

Gait referenceGait(const std::string &name)
{
    auto gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + name + ".json");
    EXPECT_TRUE(gait) << name;
    return gait ? *gait : Gait{};
}

// The noisy-sensors profile's effects (robots/profiles/noisy-sensors.json).
ServoEffects noisySensors()
{
    ServoEffects e;
    e.angleNoiseRad = 0.01;
    e.encoderStepRad = 0.005;
    return e;
}

std::unique_ptr<RobotPlant> odePlant(const Organism &organism, const ServoEffects &effects = {})
{
    std::unique_ptr<RobotPlant> plant = std::make_unique<SteppingSession>(organism, SimConfig{});
    if (effects.any())
        plant = std::make_unique<ServoEffectPlant>(std::move(plant), effects);
    return plant;
}

FailureScenario scenario(const std::string &text, int moduleCount)
{
    auto s = FailureScenario::parse(text, moduleCount);
    EXPECT_TRUE(s) << text;
    return s ? *s : FailureScenario{};
}

struct Outcome
{
    std::optional<ModuleDiagnosis> first;       // the struck module's first diagnosis after onset
    bool otherModule = false;                   // any other module diagnosed
    bool beforeOnset = false;                   // anything diagnosed before the failure struck
    ModuleDiagnosis last;                       // the struck module at the end
};

Outcome replay(const WalkTrace &trace, int moduleId, double onset)
{
    EXPECT_GT(trace.periods(), 0u);
    ModuleDiagnoser diagnoser(trace.moduleCount);
    Outcome out;
    const auto onsetUs = std::uint64_t(onset * 1e6);
    for (std::size_t i = 0; i < trace.periods(); ++i) {
        diagnoser.observe(trace.timeUs[i], trace.commandedAt(i), trace.anglesAt(i), trace.ratesAt(i));
        for (int k = 0; k < trace.moduleCount; ++k) {
            const ModuleDiagnosis &d = diagnoser.modules()[std::size_t(k)];
            if (d.health == ModuleHealth::Healthy)
                continue;
            if (trace.timeUs[i] < onsetUs)
                out.beforeOnset = true;
            else if (k + 1 != moduleId)
                out.otherModule = true;
            else if (!out.first)
                out.first = d;
        }
    }
    out.last = diagnoser.modules()[std::size_t(moduleId - 1)];
    return out;
}

// A failure of `text` striking module `moduleId` at `onset` s of a walk.
Outcome strike(RobotPlant &plant, const std::string &name, const std::string &text, int moduleId, double onset,
               double seconds)
{
    const TimedFailure f{onset, scenario(text, plant.moduleCount())};
    return replay(recordWalk(plant, referenceGait(name), seconds, std::span(&f, 1)), moduleId, onset);
}

double delay(const ModuleDiagnosis &d, double onset)
{
    return double(d.sinceUs) * 1e-6 - onset;
}

TEST(ModuleDiagnoser, StuckAtZeroMidWalkOnOde)
{
    auto plant = odePlant(robot("snake5"));
    const Outcome o = strike(*plant, "snake5", "3:stuck=0", 3, 5.0, 9.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Stuck);
    EXPECT_NEAR(o.first->value, 0.0, 0.03);
    EXPECT_LE(delay(*o.first, 5.0), 2.0);
    // The estimated onset: no later than the diagnosis, and near the truth.
    EXPECT_LE(o.first->onsetUs, o.first->sinceUs);
    EXPECT_NEAR(double(o.first->onsetUs) * 1e-6, 5.0, 0.5);
    EXPECT_FALSE(o.otherModule);
    EXPECT_FALSE(o.beforeOnset);
    EXPECT_EQ(o.last.health, ModuleHealth::Stuck);
}

TEST(ModuleDiagnoser, StuckAtAnAngleNamesTheAngle)
{
    auto plant = odePlant(robot("snake4"));
    const Outcome o = strike(*plant, "snake4", "2:stuck=0.35", 2, 6.1, 10.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Stuck);
    EXPECT_NEAR(o.first->value, 0.35, 0.03);
    EXPECT_LE(delay(*o.first, 6.1), 2.0);
    EXPECT_FALSE(o.otherModule);
}

TEST(ModuleDiagnoser, LimpMidWalkOnOde)
{
    auto plant = odePlant(robot("snake5"));
    const Outcome o = strike(*plant, "snake5", "1:limp", 1, 5.0, 9.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Limp);
    EXPECT_LE(delay(*o.first, 5.0), 2.0);
    EXPECT_FALSE(o.otherModule);
    EXPECT_FALSE(o.beforeOnset);
}

TEST(ModuleDiagnoser, StuckOnTheLizardsLeg)
{
    auto plant = odePlant(robot("lizard"));
    const Outcome o = strike(*plant, "lizard", "6:stuck=0", 6, 9.3, 13.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Stuck);
    EXPECT_NEAR(o.first->value, 0.0, 0.03);
    EXPECT_LE(delay(*o.first, 9.3), 2.0);
    EXPECT_FALSE(o.otherModule);
}

TEST(ModuleDiagnoser, StuckWithNoisySensors)
{
    auto plant = odePlant(robot("snake5"), noisySensors());
    const Outcome o = strike(*plant, "snake5", "2:stuck=0", 2, 9.3, 13.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Stuck);
    EXPECT_NEAR(o.first->value, 0.0, 0.03); // averaged below the 0.01 rad noise
    EXPECT_LE(delay(*o.first, 9.3), 2.0);
    EXPECT_FALSE(o.otherModule);
}

TEST(ModuleDiagnoser, ClearsWhenTheModuleFollowsAgain)
{
    auto plant = odePlant(robot("snake5"));
    const FailureScenario stuck = scenario("3:stuck=0", 5);
    const TimedFailure timeline[] = {{5.0, stuck}, {9.0, FailureScenario{}}};
    const Outcome o = replay(recordWalk(*plant, referenceGait("snake5"), 14.0, timeline), 3, 5.0);
    ASSERT_TRUE(o.first);
    EXPECT_EQ(o.first->health, ModuleHealth::Stuck);
    EXPECT_EQ(o.last.health, ModuleHealth::Healthy);
}

TEST(ModuleDiagnoser, NoAlarmOnHealthyNoisyWalks)
{
    // A quick variant of the false-alarm measurement (bench_diagnosis: 10
    // minutes per shipped robot, docs/protocol.md).
    for (const char *name : {"snake3", "snake5", "cross", "lizard"}) {
        auto plant = odePlant(robot(name), noisySensors());
        const WalkTrace trace = recordWalk(*plant, referenceGait(name), 40.0, {});
        const Outcome o = replay(trace, 1, 0.0);
        EXPECT_FALSE(o.first) << name;
        EXPECT_FALSE(o.otherModule) << name;
    }
}

#ifdef LOCO_HAVE_MUJOCO
std::unique_ptr<RobotPlant> mujocoPlant(const Organism &organism, const ServoEffects &effects = {})
{
    auto plant = MujocoPlant::create(organism, SimConfig{});
    EXPECT_TRUE(plant);
    if (!plant)
        return nullptr;
    std::unique_ptr<RobotPlant> out = std::move(*plant);
    if (effects.any())
        out = std::make_unique<ServoEffectPlant>(std::move(out), effects);
    return out;
}

TEST(ModuleDiagnoser, StuckAndLimpOnMujoco)
{
    auto plant = mujocoPlant(robot("snake5"));
    ASSERT_TRUE(plant);
    const Outcome stuck = strike(*plant, "snake5", "4:stuck=0", 4, 9.3, 13.0);
    ASSERT_TRUE(stuck.first);
    EXPECT_EQ(stuck.first->health, ModuleHealth::Stuck);
    EXPECT_NEAR(stuck.first->value, 0.0, 0.03);
    EXPECT_LE(delay(*stuck.first, 9.3), 2.0);
    EXPECT_FALSE(stuck.otherModule);
    const Outcome limp = strike(*plant, "snake5", "2:limp", 2, 5.0, 9.0);
    ASSERT_TRUE(limp.first);
    EXPECT_EQ(limp.first->health, ModuleHealth::Limp);
    EXPECT_LE(delay(*limp.first, 5.0), 2.0);
}

TEST(ModuleDiagnoser, NoAlarmOnAHealthyNoisyMujocoWalk)
{
    auto plant = mujocoPlant(robot("snake5"), noisySensors());
    ASSERT_TRUE(plant);
    const Outcome o = replay(recordWalk(*plant, referenceGait("snake5"), 40.0, {}), 1, 0.0);
    EXPECT_FALSE(o.first);
    EXPECT_FALSE(o.otherModule);
}
#endif

// Weak, on a module that follows its servo at a quarter of the speed (a
// servo with too little torque for its load): the plants' weak modules
// either cope (their loads are light) or sag like limp ones, so the mode
// is shown on a first-order module of known lag.
TEST(ModuleDiagnoser, WeakModuleLagsWithAConsistentRatio)
{
    ModuleDiagnoser diagnoser(2);
    const double dt = 0.01;
    double angle[2] = {0, 0};
    std::optional<ModuleDiagnosis> weak;
    for (int i = 0; i < 1000; ++i) {
        const double t = i * dt;
        const double cmd = 0.5 * std::sin(2 * 3.141592653589793 * 0.3 * t);
        const double commanded[2] = {cmd, cmd};
        double rates[2];
        for (int k = 0; k < 2; ++k) {
            const double share = (k == 1 && t >= 4.0) ? 0.25 : 1.0;
            rates[k] = share * std::clamp(5.0 * (cmd - angle[k]), -3.2, 3.2);
        }
        diagnoser.observe(std::uint64_t(std::llround(t * 1e6)), commanded, angle, rates);
        for (int k = 0; k < 2; ++k)
            angle[k] += rates[k] * dt;
        EXPECT_EQ(diagnoser.modules()[0].health, ModuleHealth::Healthy);
        if (!weak && diagnoser.modules()[1].health != ModuleHealth::Healthy)
            weak = diagnoser.modules()[1];
    }
    ASSERT_TRUE(weak);
    EXPECT_EQ(weak->health, ModuleHealth::Weak);
    EXPECT_NEAR(weak->value, 0.25, 0.1);
    EXPECT_LE(double(weak->sinceUs) * 1e-6 - 4.0, 2.0);
    EXPECT_EQ(diagnoser.scenario().failure(2).health, ModuleHealth::Weak);
    EXPECT_EQ(diagnoser.scenario().failures().size(), 1u);
}

TEST(ModuleDiagnoser, ResetForgetsTheDiagnosis)
{
    auto plant = odePlant(robot("snake3"));
    const TimedFailure f{2.0, scenario("2:stuck=0", 3)};
    const WalkTrace trace = recordWalk(*plant, referenceGait("snake3"), 6.0, std::span(&f, 1));
    ModuleDiagnoser diagnoser(3);
    for (std::size_t i = 0; i < trace.periods(); ++i)
        diagnoser.observe(trace.timeUs[i], trace.commandedAt(i), trace.anglesAt(i), trace.ratesAt(i));
    ASSERT_EQ(diagnoser.modules()[1].health, ModuleHealth::Stuck);
    EXPECT_EQ(diagnoser.scenario().failure(2).health, ModuleHealth::Stuck);
    diagnoser.reset();
    EXPECT_TRUE(diagnoser.scenario().isHealthy());
}

} // namespace
} // namespace loco
