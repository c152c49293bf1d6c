// SPDX-License-Identifier: GPL-3.0-or-later
// The opt-in fast path (QuickStep) and the reference path: determinism of
// QuickStep's shuffles, the guard on it, and the reference gaits' fitness.
#include "../support/simtestsupport.h"

#include "fitness/evaluation.h"
#include "gait/gait.h"
#include "sim/steprandom.h"

#include <thread>

using namespace loco;
using loco::test::forwardWave;
using loco::test::kShippedRobots;
using loco::test::robot;

namespace {

Evaluation runWave(const Organism &organism, const SimConfig &config, double seconds)
{
    const Simulator simulator(organism, config);
    SimOptions options;
    options.record = true;
    return evaluate(simulator, CpgKind::Sine, forwardWave(organism.moduleCount()), {Task::Forward, {}, seconds},
                    options);
}

void expectSameRun(const Evaluation &a, const Evaluation &b)
{
    EXPECT_EQ(a.fitness, b.fitness);
    EXPECT_EQ(a.sim.endBodyPositions, b.sim.endBodyPositions);
    EXPECT_EQ(a.sim.trajectory.toCsv(), b.sim.trajectory.toCsv());
}

} // namespace

// ODE's QuickStep shuffles its rows with dRandInt(); ours answers while a
// world steps. If the dynamic linker bound ODE's call to ODE's own function
// instead (a library built with -Bsymbolic, say), this is the test that says so.
TEST(FastPath, QuickStepDrawsItsShufflesFromTheSteppingWorld)
{
    const long long before = stepRandomCalls();
    runWave(robot("quadruped"), fastSimConfig(), 0.5);
    EXPECT_GT(stepRandomCalls(), before);

    const long long atReference = stepRandomCalls();
    runWave(robot("quadruped"), referenceSimConfig(), 0.5);
    EXPECT_EQ(stepRandomCalls(), atReference) << "dWorldStep draws no shuffles";
}

// With ODE's process-wide seed, a second run continued the first's random
// sequence and a second thread interleaved with it: neither reproduced.
TEST(FastPath, QuickStepRunsAreBitIdenticalAgainAndBesideAnotherThread)
{
    const Organism quadruped = robot("quadruped"), lizard = robot("lizard");
    const SimConfig fast = fastSimConfig();
    const Evaluation first = runWave(quadruped, fast, 3.0);
    const Evaluation again = runWave(quadruped, fast, 3.0);
    expectSameRun(first, again);

    const Evaluation lizardAlone = runWave(lizard, fast, 3.0);
    Evaluation beside, lizardBeside;
    std::thread other([&] { lizardBeside = runWave(lizard, fast, 3.0); });
    beside = runWave(quadruped, fast, 3.0);
    other.join();
    expectSameRun(first, beside);
    expectSameRun(lizardAlone, lizardBeside);
}

TEST(FastPath, GuardTripsOnAnExplodingWorld)
{
    SimConfig absurd = fastSimConfig();
    absurd.gain = 1e4;
    absurd.maxJointSpeed = 1e4;
    absurd.torqueLimit = 1e7;
    absurd.dt = 0.05;
    const Evaluation e = runWave(robot("snake5"), absurd, 5.0);
    EXPECT_TRUE(e.sim.unstable);
    EXPECT_EQ(e.fitness, kUnstableFitness);
    EXPECT_LT(e.sim.simulatedTime, 5.0);
}

// The default is the reference path, and it still gives every shipped
// robot's reference gait (CMA-ES, 400 evaluations, seed 1: tests/data/
// reference-gaits) the fitness it was found with. QuickStep is opt-in
// because it does not (docs/performance.md, "Contact-rich robots").
TEST(FastPath, ReferenceGaitsKeepTheirFitnessOnTheDefaultPath)
{
    EXPECT_EQ(SimConfig(), referenceSimConfig());
    for (const char *name : kShippedRobots) {
        const auto gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + name + ".json");
        ASSERT_TRUE(gait) << gait.error().toString();
        ASSERT_TRUE(gait->fitness) << name;
        EXPECT_EQ(gait->config, referenceSimConfig()) << name;
        const Simulator simulator(robot(name), SimConfig());
        const Evaluation e = evaluate(simulator, gait->kind, gait->parameters, {gait->task, gait->weights, gait->duration});
        EXPECT_NEAR(e.fitness, *gait->fitness, 1e-9 * std::max(1.0, std::fabs(*gait->fitness))) << name;
        EXPECT_GT(e.motion.dx, 0.1) << name << " walks forward";
    }
}
