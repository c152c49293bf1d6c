// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator: rest, motion, failures, the guard, reproducibility.
#include "../support/simtestsupport.h"

#include "cpg/cpg.h"
#include "fitness/evaluation.h"
#include "render/camera.h"
#include "render/offscreenrenderer.h"

#include <thread>

using namespace loco;
using loco::test::forwardWave;
using loco::test::robot;

namespace {

Evaluation runWave(const Organism &organism, const FailureScenario &failures = {}, SimConfig config = {},
                   double seconds = 10.0, bool record = false)
{
    const Simulator sim(organism, config, failures);
    SimOptions options;
    options.record = record;
    return evaluate(sim, CpgKind::Sine, forwardWave(organism.moduleCount()), {Task::Forward, {}, seconds}, options);
}

std::vector<double> zeroGait(int modules)
{
    std::vector<double> p;
    for (int i = 0; i < modules; ++i)
        p.insert(p.end(), {0.2, 0.0, 1.0});
    return p;
}

} // namespace

TEST(Simulator, ZeroGaitStaysPut)
{
    for (const char *name : loco::test::kShippedRobots) {
        const Organism organism = robot(name);
        const Simulator sim(organism, SimConfig());
        const Evaluation e = evaluate(sim, CpgKind::Sine, zeroGait(organism.moduleCount()), {});
        ASSERT_FALSE(e.sim.unstable) << name << ": " << e.sim.unstableReason;
        for (std::size_t i = 0; i < e.sim.startCentres.size(); ++i)
            EXPECT_LT((e.sim.endCentres[i] - e.sim.startCentres[i]).norm(), 0.001) << name << " module " << i + 1;
        EXPECT_LT(std::fabs(e.motion.dheading), 0.01) << name;
    }
}

TEST(Simulator, PositiveAngleLiftsTheHeadHalf)
{
    // snake3 holds module 3 at +0.5 rad (A sin(π/2) with f = 0): its free
    // east (head) half rises off the ground, the rest stays down.
    const Organism snake = robot("snake3");
    const Simulator sim(snake, SimConfig());
    const std::vector<double> hold{0, 0, 0, 0, 0, 0, 0.0, 0.5, M_PI / 2};
    const auto cpg = makeCpg(CpgKind::Sine, 3, hold);
    SimOptions options;
    options.duration = 2.0;
    WorldSnapshot last;
    options.observer = [&](const WorldSnapshot &s) {
        last = s;
        return true;
    };
    const SimResult r = sim.run(*cpg, options);
    ASSERT_FALSE(r.unstable) << r.unstableReason;
    ASSERT_EQ(last.boxes.size(), 6u);
    const BoxSnapshot &body = last.boxes[4], &head = last.boxes[5];
    ASSERT_TRUE(head.headHalf);
    ASSERT_EQ(head.moduleId, 3);
    EXPECT_GT(head.position[2] - body.position[2], 0.01);
    EXPECT_LT(last.boxes[0].position[2], 0.051);
}

TEST(Simulator, TravellingWaveMovesSnake5Forward)
{
    const Evaluation e = runWave(robot("snake5"));
    ASSERT_FALSE(e.sim.unstable) << e.sim.unstableReason;
    EXPECT_GT(e.motion.dx, 0.1);
    EXPECT_LT(std::fabs(e.motion.dheading), 0.05);
    EXPECT_GT(e.fitness, 0.1);
    // The mirrored wave (c = +3) goes the other way.
    const Organism snake = robot("snake5");
    const Simulator sim(snake, SimConfig());
    const Evaluation back = evaluate(sim, CpgKind::Sine, travellingWave(5, 3.0, M_PI / 5, 0.2), {});
    EXPECT_LT(back.motion.dx, -0.1);
}

TEST(Simulator, DefaultTimeStepIsConverged)
{
    // docs/simulation.md: halving dt changes the reference gait's fitness by
    // < 5 %; the cross, whose wave barely moves it, by a few millimetres and
    // milliradians (its contacts are sensitive at every dt).
    SimConfig half;
    half.dt = SimConfig().dt / 2;
    const double coarse = runWave(robot("snake5")).fitness;
    const double fine = runWave(robot("snake5"), {}, half).fitness;
    EXPECT_LT(std::fabs(coarse - fine), 0.05 * std::fabs(fine)) << "snake5: " << coarse << " vs " << fine;
    const Evaluation cross = runWave(robot("cross"));
    const Evaluation crossFine = runWave(robot("cross"), {}, half);
    EXPECT_LT(std::fabs(cross.motion.dx - crossFine.motion.dx), 0.005) << cross.motion.dx << " vs " << crossFine.motion.dx;
    EXPECT_LT(std::fabs(cross.motion.dheading - crossFine.motion.dheading), 0.005);
}

TEST(Simulator, StuckModuleHoldsItsAngle)
{
    FailureScenario failures;
    failures.set(3, {ModuleHealth::Stuck, 0.4});
    const Evaluation e = runWave(robot("snake5"), failures, {}, 10.0, true);
    ASSERT_FALSE(e.sim.unstable) << e.sim.unstableReason;
    ASSERT_FALSE(e.sim.trajectory.empty());
    double worst = 0;
    for (const TrajectorySample &s : e.sim.trajectory.samples)
        worst = std::max(worst, std::fabs(s.angles[2] - 0.4));
    EXPECT_LT(worst, 0.01);
    // Its healthy neighbours still follow their targets.
    const TrajectorySample &late = e.sim.trajectory.samples.back();
    EXPECT_NE(late.angles[1], 0.0);
}

TEST(Simulator, StuckLimpOrWeakModulesNeverTripTheGuard)
{
    for (const char *name : loco::test::kShippedRobots) {
        const Organism organism = robot(name);
        for (int id = 1; id <= organism.moduleCount(); ++id) {
            for (const ModuleFailure f : {ModuleFailure{ModuleHealth::Stuck, 0.0}, ModuleFailure{ModuleHealth::Limp, 0},
                                          ModuleFailure{ModuleHealth::Weak, 0.2}}) {
                FailureScenario failures;
                failures.set(id, f);
                const Evaluation e = runWave(organism, failures, {}, 3.0);
                EXPECT_FALSE(e.sim.unstable) << name << " " << failures.toString() << ": " << e.sim.unstableReason;
            }
        }
    }
}

TEST(Simulator, LimpModuleLagsItsTarget)
{
    FailureScenario failures;
    failures.set(1, {ModuleHealth::Limp, 0});
    const Evaluation e = runWave(robot("snake5"), failures, {}, 10.0, true);
    double lag = 0;
    for (const TrajectorySample &s : e.sim.trajectory.samples)
        lag = std::max(lag, std::fabs(s.targets[0] - s.angles[0]));
    EXPECT_GT(lag, 0.2);
}

TEST(Simulator, GuardCatchesAbsurdConfigWithoutCrashing)
{
    SimConfig absurd;
    absurd.gain = 1e4;
    absurd.maxJointSpeed = 1e4;
    absurd.torqueLimit = 1e7;
    absurd.dt = 0.05;
    const Evaluation e = runWave(robot("snake5"), {}, absurd, 5.0);
    EXPECT_TRUE(e.sim.unstable);
    EXPECT_FALSE(e.sim.unstableReason.empty());
    EXPECT_EQ(e.fitness, kUnstableFitness);
    EXPECT_LT(e.sim.simulatedTime, 5.0);

    SimConfig tight;
    tight.maxLinearSpeed = 1e-6; // any motion at all is "too fast"
    const Evaluation caught = runWave(robot("snake3"), {}, tight, 2.0);
    EXPECT_TRUE(caught.sim.unstable);
    EXPECT_NE(caught.sim.unstableReason.find("m/s"), std::string::npos) << caught.sim.unstableReason;
}

TEST(Simulator, BitIdenticalSequentiallyAndOnTwoThreads)
{
    const Organism a = robot("snake5"), b = robot("lizard");
    const Evaluation a1 = runWave(a, {}, {}, 5.0, true), b1 = runWave(b, {}, {}, 5.0, true);
    const Evaluation a2 = runWave(a, {}, {}, 5.0, true);
    EXPECT_EQ(a1.fitness, a2.fitness);

    Evaluation a3, b3;
    std::thread t1([&] { a3 = runWave(a, {}, {}, 5.0, true); });
    std::thread t2([&] { b3 = runWave(b, {}, {}, 5.0, true); });
    t1.join();
    t2.join();
    for (const auto &[x, y] : {std::pair{&a1, &a3}, std::pair{&b1, &b3}}) {
        EXPECT_EQ(x->fitness, y->fitness);
        EXPECT_EQ(x->sim.endBodyPositions, y->sim.endBodyPositions);
        ASSERT_EQ(x->sim.trajectory.samples.size(), y->sim.trajectory.samples.size());
        EXPECT_EQ(x->sim.trajectory.toCsv(), y->sim.trajectory.toCsv());
        for (std::size_t i = 0; i < x->sim.trajectory.samples.size(); ++i)
            ASSERT_EQ(x->sim.trajectory.samples[i].bodies, y->sim.trajectory.samples[i].bodies) << i;
    }
}

TEST(Simulator, TrajectoryCsvHasAColumnPerValue)
{
    const Evaluation e = runWave(robot("snake3"), {}, {}, 1.0, true);
    const std::string csv = e.sim.trajectory.toCsv();
    const std::string header = csv.substr(0, csv.find('\n'));
    EXPECT_EQ(std::count(header.begin(), header.end(), ','), 4 * 7 + 3 + 3); // 4 bodies, 3 targets, 3 angles
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 100);           // header + 1 s at dt 0.01
    EXPECT_EQ(header.substr(0, 12), "time,body1_x");
}

TEST(Simulator, ObserverCanStopARunAndSnapshotsRender)
{
    const Organism snake = robot("snake5");
    const Simulator sim(snake, SimConfig());
    const auto cpg = makeCpg(CpgKind::Sine, 5, forwardWave(5));
    int calls = 0;
    WorldSnapshot seen;
    SimOptions options;
    options.duration = 10;
    options.observeEvery = 10;
    options.observer = [&](const WorldSnapshot &s) {
        seen = s;
        return ++calls < 5;
    };
    const SimResult r = sim.run(*cpg, options);
    EXPECT_TRUE(r.stoppedByObserver);
    EXPECT_EQ(calls, 5);
    EXPECT_LT(r.simulatedTime, 1.0);
    ASSERT_EQ(seen.boxes.size(), 10u);

    // A simulated frame has robot pixels that differ from the empty scene.
    OffscreenRenderer renderer(160, 120);
    ASSERT_TRUE(renderer.isValid()) << renderer.lastError();
    const Camera camera = Camera::framing(seen, 160.0 / 120.0);
    ASSERT_TRUE(renderer.render(seen, camera));
    const std::vector<std::uint8_t> withRobot = renderer.rgba();
    ASSERT_TRUE(renderer.render(WorldSnapshot{}, camera));
    int differing = 0;
    for (std::size_t i = 0; i < withRobot.size(); i += 4)
        differing += std::abs(int(withRobot[i]) - int(renderer.rgba()[i])) > 30 ? 1 : 0;
    EXPECT_GT(differing, 500);
}
