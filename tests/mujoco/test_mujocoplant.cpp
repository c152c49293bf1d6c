// SPDX-License-Identifier: GPL-3.0-or-later
// The MuJoCo robot plant: the MJCF of core/export stepped in MuJoCo, with a
// profile's scales on the compiled model, and a credible robot for every
// shape a user can draw (docs/export.md, "A credible MuJoCo robot").
#include "mujocoplant.h"

#include "cpg/cpg.h"
#include "cpg/travellingwave.h"
#include "hardware/robotprofile.h"
#include "sim/servoeffectplant.h"
#include "sim/simulator.h"
#include "sim/steppingsession.h"

#include "../support/simtestsupport.h"

#include <array>
#include <cmath>
#include <map>
#include <cstdio>

namespace loco {
namespace {

using test::fromGrid;
using test::robot;

std::unique_ptr<MujocoPlant> plantOf(const Organism &organism, const SimConfig &config = {},
                                     const ModuleScales &scales = {}, std::optional<double> kv = std::nullopt)
{
    auto plant = MujocoPlant::create(organism, config, FailureScenario{}, scales, kv);
    EXPECT_TRUE(plant) << (plant ? "" : plant.error().toString());
    return plant ? std::move(*plant) : nullptr;
}

struct WaveRun
{
    double dx = 0;
    double dy = 0;
    int resets = 0;
    std::string problem;
    double largestAngle = 0;
};

// The forward wave as the simulator runs it: settle with every target 0,
// then the sine CPG's targets every step.
WaveRun runWave(RobotPlant &plant, double seconds, const SimConfig &config = {})
{
    const int m = plant.moduleCount();
    const long long settle = std::llround(config.settleTime / config.dt);
    for (long long s = 0; s < settle; ++s)
        plant.step(std::vector<double>(static_cast<std::size_t>(m), 0.0));
    const PlantPose start = plant.pose();
    const int resetsBefore = plant.resets();
    auto cpg = makeCpg(CpgKind::Sine, m, forwardWave(m));
    EXPECT_TRUE(cpg);
    WaveRun run;
    const long long steps = std::llround(seconds / config.dt);
    for (long long s = 0; s < steps; ++s) {
        const auto targets = cpg->targets();
        plant.step(std::vector<double>(targets.begin(), targets.end()));
        cpg->step(config.dt, plant.angles());
        for (double a : plant.angles())
            run.largestAngle = std::max(run.largestAngle, std::fabs(a));
    }
    const PlantPose end = plant.pose();
    run.dx = end.x - start.x;
    run.dy = end.y - start.y;
    run.resets = plant.resets() - resetsBefore;
    run.problem = plant.lastProblem();
    return run;
}

TEST(MujocoPlant, Snake5FollowsTheWaveAndCrawlsForward)
{
    auto plant = plantOf(robot("snake5"));
    ASSERT_TRUE(plant);
    EXPECT_EQ(plant->moduleCount(), 5);
    EXPECT_NEAR(plant->pose().x, 0.2, 1e-9);
    const WaveRun run = runWave(*plant, 10);
    std::printf("[ mujoco   ] snake5 wave 10 s: dx %.4f m, dy %.4f m\n", run.dx, run.dy);
    EXPECT_EQ(run.resets, 0) << run.problem;
    EXPECT_GT(run.largestAngle, 0.4) << "the hinges follow the wave (amplitude 0.63 rad)";
    EXPECT_GT(run.dx, 0.1);
    EXPECT_LT(std::fabs(run.dy), 0.05);
}

TEST(MujocoPlant, ResetReturnsToTheRestPose)
{
    auto plant = plantOf(robot("snake5"));
    ASSERT_TRUE(plant);
    runWave(*plant, 2);
    plant->reset();
    for (double a : plant->angles())
        EXPECT_EQ(a, 0.0);
    EXPECT_NEAR(plant->pose().x, 0.2, 1e-9);
    EXPECT_EQ(plant->pose().heading, 0.0);
}

TEST(MujocoPlant, ScalesAndServoDampingSetTheCompiledModel)
{
    const SimConfig config;
    ModuleScales scales;
    scales.gain = {1, 0.5, 1, 1, 1};
    scales.torque = {1, 1, 0.25, 1, 1};
    scales.mass = {2, 1, 1, 1, 1};
    auto plant = plantOf(robot("snake5"), config, scales, 8.0);
    ASSERT_TRUE(plant);
    const mjModel &m = plant->model();
    EXPECT_EQ(plant->servoKv(), 8.0);
    const int a2 = mj_name2id(&m, mjOBJ_ACTUATOR, "m2_servo"), a3 = mj_name2id(&m, mjOBJ_ACTUATOR, "m3_servo");
    EXPECT_DOUBLE_EQ(m.actuator_gainprm[mjNGAIN * a2], config.gain * 0.5 * 8.0);
    EXPECT_DOUBLE_EQ(m.actuator_biasprm[mjNBIAS * a2 + 2], -8.0);
    EXPECT_DOUBLE_EQ(m.actuator_forcerange[2 * a3 + 1], config.torqueLimit * 0.25);
    EXPECT_DOUBLE_EQ(m.body_mass[mj_name2id(&m, mjOBJ_BODY, "m1_head")], config.moduleMass);
    EXPECT_DOUBLE_EQ(m.body_mass[mj_name2id(&m, mjOBJ_BODY, "m2_head")], config.moduleMass / 2);
    // And the physics feels it: module 2 rises slower than module 4.
    for (int s = 0; s < 8; ++s)
        plant->step(std::vector<double>(5, 0.4));
    EXPECT_LT(plant->angles()[1], 0.8 * plant->angles()[3]);
}

TEST(MujocoPlant, LimpModulesHangAndStuckOnesHold)
{
    auto plant = plantOf(robot("snake5"));
    ASSERT_TRUE(plant);
    plant->setFailures(*FailureScenario::parse("2:stuck=0.3,4:limp", 5));
    for (int s = 0; s < 200; ++s)
        plant->step(std::vector<double>(5, -0.4));
    EXPECT_NEAR(plant->angles()[1], 0.3, 0.05) << "stuck at 0.3 whatever the command";
    EXPECT_NEAR(plant->angles()[0], -0.4, 0.05);
    EXPECT_GT(std::fabs(plant->angles()[3] - -0.4), 0.1) << "a limp hinge does not follow";
}

// Every shipped robot and shapes a user can draw that the MJCF once got
// wrong (big blocks, where most docks close loops), with loops, flat yaw
// modules, T and L: under the forward wave for 5 s the MuJoCo robot stays
// within the plausibility guard's limits (no reset) and its hinges move.
struct Shape
{
    const char *name;
    const char *grid; // empty: robots/NAME.grid
};
const Shape kShapes[] = {
    {"snake3", ""}, {"snake4", ""}, {"snake5", ""}, {"cross", ""}, {"s-shape", ""}, {"lizard", ""},
    {"quadruped", ""},
    {"block4x4", ">>>>\n>>>>\n>>>>\n>>>>\n"},
    {"block6x6", ">>>>>>\n>>>>>>\n>>>>>>\n>>>>>>\n>>>>>>\n>>>>>>\n"},
    {"ring", ">>v\n^.v\n^<<\n"},
    {"yaw-snake", "EEEEE\n"},
    {"tee", ">>>\n.v.\n.v.\n"},
    {"ell", "v..\nv..\n>>>\n"},
};

double odeDx(const Organism &organism, double seconds)
{
    const int m = organism.moduleCount();
    auto cpg = makeCpg(CpgKind::Sine, m, forwardWave(m));
    SimOptions options;
    options.duration = seconds;
    const SimResult r = Simulator(organism, SimConfig{}).run(*cpg, options);
    double dx = 0;
    for (std::size_t i = 0; i < r.startCentres.size(); ++i)
        dx += (r.endCentres[i].x() - r.startCentres[i].x()) / double(r.startCentres.size());
    return r.unstable ? NAN : dx;
}

TEST(MujocoShapes, EveryShapeStaysWithinTheGuardsLimitsUnderTheWave)
{
    const SimConfig config;
    for (const Shape &shape : kShapes) {
        SCOPED_TRACE(shape.name);
        const Organism organism = *shape.grid ? fromGrid(std::string("name: ") + shape.name + "\n\n" + shape.grid)
                                              : robot(shape.name);
        auto plant = plantOf(organism);
        ASSERT_TRUE(plant);
        const WaveRun run = runWave(*plant, 5);
        std::printf("[ mujoco   ] %-10s %2d modules, 5 s wave: centre dx %+.4f m dy %+.4f m in MuJoCo, dx %+.4f m in "
                    "ODE; largest angle %.2f rad\n",
                    shape.name, organism.moduleCount(), run.dx, run.dy, odeDx(organism, 5), run.largestAngle);
        EXPECT_EQ(run.resets, 0) << run.problem;
        EXPECT_GT(run.largestAngle, 0.1) << "the hinges move";
        for (int w = 0; w < mjNWARNING; ++w)
            EXPECT_EQ(plant->data().warning[w].number, 0) << "MuJoCo warning " << w << " (a full contact buffer, "
                                                                                     "an unstable step, ...)";
    }
}

// A line of hinges between the same two rigid parts is one joint in the
// MJCF, every module's servo on it (docs/export.md): the servos' torques
// add, so the line swings to the mean of their targets. In the 4 x 4
// block under the wave the four targets of a line are sines a third of a
// turn apart (two of them equal): their mean has a quarter of the
// amplitude, a swing of 2 × 0.628 / 4 = 0.314 rad.
TEST(MujocoShapes, ServosOnOneHingeLineAddUp)
{
    const Organism block = fromGrid("name: block4x4\n\n>>>>\n>>>>\n>>>>\n>>>>\n");
    auto plant = plantOf(block);
    ASSERT_TRUE(plant);
    EXPECT_EQ(plant->model().nu, 16) << "a servo per module";
    // Side by side, pitch modules dock body to body: the columns' bodies and
    // the heads before them are rigid parts, and the last column's heads
    // dangle each on its own hinge.
    EXPECT_EQ(plant->model().njnt, 1 + 3 + 4) << "the free root, three lines, four lone hinges";
    const int m = plant->moduleCount();
    auto cpg = makeCpg(CpgKind::Sine, m, forwardWave(m));
    double low = 1, high = -1;
    for (int s = 0; s < 1000; ++s) {
        const auto targets = cpg->targets();
        plant->step(std::vector<double>(targets.begin(), targets.end()));
        cpg->step(0.01, plant->angles());
        EXPECT_EQ(plant->angles()[0], plant->angles()[4]) << "modules 1 and 5 turn on one line";
        if (s >= 200) {
            low = std::min(low, plant->angles()[0]);
            high = std::max(high, plant->angles()[0]);
        }
    }
    EXPECT_NEAR(high - low, 2 * kForwardWave.amplitude / 4, 0.03);
}

// The shipped profiles on both engines, as loco-robotd builds its robot:
// each changes the walk it says it changes (docs/robot-profile.md's table
// is this test's output).
std::unique_ptr<RobotPlant> profiledPlant(bool mujoco, const Organism &organism, const std::optional<RobotProfile> &p)
{
    const SimConfig config = p ? p->config : SimConfig{};
    const ModuleScales scales = p ? p->scales : ModuleScales{};
    std::unique_ptr<RobotPlant> plant;
    if (mujoco)
        plant = plantOf(organism, config, scales, p ? p->servoKv : std::nullopt);
    else
        plant = std::make_unique<SteppingSession>(organism, config, FailureScenario{}, scales);
    if (p && p->effects.any())
        plant = std::make_unique<ServoEffectPlant>(std::move(plant), p->effects);
    return plant;
}

TEST(MujocoProfiles, ShippedProfilesChangeTheWalkOnBothEngines)
{
    const Organism snake = robot("snake5");
    std::map<std::string, std::array<double, 2>> dx;
    for (const char *name : {"none", "worn-snake5", "heavy-snake5", "slippery", "noisy-sensors"}) {
        std::optional<RobotProfile> profile;
        if (std::string(name) != "none") {
            auto loaded = loadRobotProfile(std::string(LOCO_SOURCE_DIR) + "/robots/profiles/" + name + ".json", 5);
            ASSERT_TRUE(loaded) << loaded.error().toString();
            profile = *loaded;
        }
        for (int engine = 0; engine < 2; ++engine) {
            auto plant = profiledPlant(engine == 1, snake, profile);
            const WaveRun run = runWave(*plant, 10);
            EXPECT_EQ(run.resets, 0) << name << ": " << run.problem;
            dx[name][static_cast<std::size_t>(engine)] = run.dx;
        }
        std::printf("[ profile  ] snake5 %-14s forward wave 10 s: dx %+.3f m ODE, %+.3f m MuJoCo\n", name, dx[name][0],
                    dx[name][1]);
    }
    for (std::size_t engine = 0; engine < 2; ++engine) {
        SCOPED_TRACE(engine == 0 ? "ode" : "mujoco");
        // Each acts (how much is the table in docs/robot-profile.md: ODE's
        // snake lifts more than it slides, so friction and mass move it little).
        for (const char *changed : {"worn-snake5", "heavy-snake5", "slippery"})
            EXPECT_NE(dx[changed][engine], dx["none"][engine]) << changed;
        EXPECT_LT(dx["slippery"][engine], dx["none"][engine]) << "less grip, less push";
        // Noise is only in what the robot reports: the sine gait ignores it.
        EXPECT_EQ(dx["noisy-sensors"][engine], dx["none"][engine]);
    }
}

} // namespace
} // namespace loco
