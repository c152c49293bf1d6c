// SPDX-License-Identifier: GPL-3.0-or-later
// The URDF and MJCF exports loaded by the real MuJoCo (docs/export.md): every
// part is a body with its mass, every hinge a limited joint, and the MJCF
// walks. A cross-check of the exports, not of either simulator's physics.
#include "cpg/cpg.h"
#include "cpg/travellingwave.h"
#include "export/mjcfwriter.h"
#include "export/urdfwriter.h"
#include "sim/robotmodel.h"
#include "sim/simconfig.h"
#include "sim/simulator.h"

#include "exportsupport.h"

#include <QTemporaryDir>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

namespace loco {
namespace {

struct ModelDeleter
{
    void operator()(mjModel *m) const { mj_deleteModel(m); }
};
struct DataDeleter
{
    void operator()(mjData *d) const { mj_deleteData(d); }
};
using Model = std::unique_ptr<mjModel, ModelDeleter>;
using Data = std::unique_ptr<mjData, DataDeleter>;

// mj_loadXML reads files only: the text goes through a temporary one. Any
// message in the error buffer, warnings included, fails the test.
Model load(const std::string &xml, const std::string &name)
{
    QTemporaryDir dir;
    EXPECT_TRUE(dir.isValid());
    const QString path = dir.filePath(QString::fromStdString(name));
    EXPECT_TRUE(exporttest::writeFile(path, xml));
    std::array<char, 1000> error{};
    Model model(mj_loadXML(path.toLocal8Bit().constData(), nullptr, error.data(), static_cast<int>(error.size())));
    EXPECT_TRUE(model) << name << ": " << error.data();
    EXPECT_STREQ(error.data(), "") << name;
    return model;
}

int bodyId(const mjModel *m, const std::string &name)
{
    return mj_name2id(m, mjOBJ_BODY, name.c_str());
}

double totalMass(const mjModel *m)
{
    double total = 0;
    for (int b = 0; b < m->nbody; ++b)
        total += m->body_mass[b];
    return total;
}

// Every hinge is limited to the simulator's stops.
int checkHinges(const mjModel *m)
{
    int hinges = 0;
    for (int j = 0; j < m->njnt; ++j) {
        if (m->jnt_type[j] != mjJNT_HINGE)
            continue;
        ++hinges;
        EXPECT_TRUE(m->jnt_limited[j]) << mj_id2name(m, mjOBJ_JOINT, j);
        EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], -std::numbers::pi / 2);
        EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], std::numbers::pi / 2);
    }
    return hinges;
}

// Each half is a body of half a module's mass, the URDF's principal inertia,
// whose centre of mass MuJoCo puts where the simulator puts the half.
void checkHalves(const mjModel *m, const RobotModel &robot, const SimConfig &config)
{
    Data data(mj_makeData(m));
    mj_forward(m, data.get());
    for (const HalfBox &half : robot.halves) {
        const std::string name = "m" + std::to_string(half.moduleId) + (half.head ? "_head" : "_body");
        const int b = bodyId(m, name);
        ASSERT_GE(b, 0) << name;
        EXPECT_DOUBLE_EQ(m->body_mass[b], config.moduleMass / 2) << name;
        const Eigen::Vector3d s = half.size;
        const double k = config.moduleMass / 2 / 12;
        std::array<double, 3> expected{k * (s.y() * s.y() + s.z() * s.z()), k * (s.x() * s.x() + s.z() * s.z()),
                                       k * (s.x() * s.x() + s.y() * s.y())};
        std::array<double, 3> actual{m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]};
        // MuJoCo may order a full tensor's principal axes its own way.
        std::sort(expected.begin(), expected.end());
        std::sort(actual.begin(), actual.end());
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_NEAR(actual[i], expected[i], 1e-12) << name;
        const Eigen::Vector3d com(data->xipos[3 * b], data->xipos[3 * b + 1], data->xipos[3 * b + 2]);
        EXPECT_LT((com - half.centre).norm(), 1e-12) << name;
    }
}

TEST(MuJoCo, LoadsEveryShippedRobotsUrdfWithEveryPart)
{
    const SimConfig config;
    for (const QString &file : exporttest::shippedRobots()) {
        const Organism organism = exporttest::robot(file);
        SCOPED_TRACE(organism.name());
        const Model m = load(organismToUrdf(organism, config), organism.name() + ".urdf");
        ASSERT_TRUE(m);
        const int modules = organism.moduleCount();
        // The world, base_link and one body per module half: nothing fused.
        EXPECT_EQ(m->nbody, 2 * modules + 2);
        const int hinges = checkHinges(m.get());
        EXPECT_EQ(hinges, modules);
        EXPECT_EQ(m->njnt, modules) << "MuJoCo fixes a URDF's root in place";
        const double expected = modules * config.moduleMass;
        EXPECT_NEAR(totalMass(m.get()), expected, 1e-9 * expected);
        std::printf("[ mujoco   ] %-10s URDF: %d bodies, %d hinges, %.17g kg\n", organism.name().c_str(), m->nbody, hinges,
                    totalMass(m.get()));
        checkHalves(m.get(), buildRobotModel(organism, config.moduleSize), config);
    }
}

TEST(MuJoCo, LoadsEveryShippedRobotsMjcfFreeOnTheGround)
{
    const SimConfig config;
    for (const QString &file : exporttest::shippedRobots()) {
        const Organism organism = exporttest::robot(file);
        SCOPED_TRACE(organism.name());
        const Model m = load(organismToMjcf(organism, config), organism.name() + ".xml");
        ASSERT_TRUE(m);
        const int modules = organism.moduleCount();
        // The world (which carries the ground plane) and one body per half.
        EXPECT_EQ(m->nbody, 2 * modules + 1);
        const int hinges = checkHinges(m.get());
        EXPECT_EQ(hinges, modules);
        ASSERT_EQ(m->njnt, modules + 1);
        EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
        EXPECT_EQ(m->jnt_bodyid[0], bodyId(m.get(), "m1_body"));
        EXPECT_EQ(m->body_parentid[bodyId(m.get(), "m1_body")], 0);
        const double expected = modules * config.moduleMass;
        EXPECT_NEAR(totalMass(m.get()), expected, 1e-9 * expected);
        std::printf("[ mujoco   ] %-10s MJCF: %d bodies, %d hinges, %.17g kg\n", organism.name().c_str(), m->nbody, hinges,
                    totalMass(m.get()));
        checkHalves(m.get(), buildRobotModel(organism, config.moduleSize), config);

        EXPECT_EQ(m->opt.timestep, config.dt);
        EXPECT_EQ(m->opt.gravity[2], config.gravity);
        int planes = 0;
        for (int g = 0; g < m->ngeom; ++g) {
            planes += m->geom_type[g] == mjGEOM_PLANE && m->geom_bodyid[g] == 0 ? 1 : 0;
            EXPECT_EQ(m->geom_friction[3 * g], config.friction);
        }
        EXPECT_EQ(planes, 1) << "one ground plane";

        // A position servo per hinge: force = kv (gain (ctrl - q) - qdot),
        // limited to the torque limit; the control is the target angle.
        ASSERT_EQ(m->nu, modules);
        for (int a = 0; a < m->nu; ++a) {
            EXPECT_EQ(m->actuator_trntype[a], mjTRN_JOINT);
            EXPECT_EQ(m->jnt_type[m->actuator_trnid[2 * a]], mjJNT_HINGE);
            EXPECT_TRUE(m->actuator_ctrllimited[a]);
            EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], std::numbers::pi / 2);
            EXPECT_TRUE(m->actuator_forcelimited[a]);
            EXPECT_EQ(m->actuator_forcerange[2 * a], -config.torqueLimit);
            EXPECT_EQ(m->actuator_forcerange[2 * a + 1], config.torqueLimit);
            const mjtNum *gain = m->actuator_gainprm + mjNGAIN * a;
            const mjtNum *bias = m->actuator_biasprm + mjNBIAS * a;
            EXPECT_GT(gain[0], 0);
            EXPECT_EQ(bias[1], -gain[0]);
            EXPECT_NEAR(bias[1] / bias[2], config.gain, 1e-12) << "kp / kv is the simulator's gain";
        }
    }
}

TEST(MuJoCo, MjcfIsTheSameEveryTimeAndRecordsWhatMadeIt)
{
    const Organism organism = exporttest::robot(exporttest::kSourceDir + QStringLiteral("/robots/quadruped.grid"));
    const std::string text = organismToMjcf(organism);
    EXPECT_EQ(text, organismToMjcf(organism));
    EXPECT_NE(text.find(std::string("loco ") + LOCO_VERSION), std::string::npos);
    EXPECT_NE(text.find(organism.contentHash()), std::string::npos);
}

// Position of the organism: the mean of the halves' centres of mass.
Eigen::Vector3d meanPosition(const mjModel *m, const mjData *d)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int b = 1; b < m->nbody; ++b)
        sum += Eigen::Vector3d(d->xipos[3 * b], d->xipos[3 * b + 1], d->xipos[3 * b + 2]);
    return sum / (m->nbody - 1);
}

// The snake's forward wave, run as the simulator runs it: a settle phase
// with every target 0, then every step the CPG's targets as the controls.
TEST(MuJoCo, Snake5TravellingWaveMovesForwardInTheMjcf)
{
    const SimConfig config;
    const Organism organism = exporttest::robot(exporttest::kSourceDir + QStringLiteral("/robots/snake5.grid"));
    const Model m = load(organismToMjcf(organism, config), "snake5.xml");
    ASSERT_TRUE(m);
    Data d(mj_makeData(m.get()));
    const int modules = organism.moduleCount();
    std::vector<int> actuator;
    for (int i = 1; i <= modules; ++i) {
        actuator.push_back(mj_name2id(m.get(), mjOBJ_ACTUATOR, ("m" + std::to_string(i) + "_servo").c_str()));
        ASSERT_GE(actuator.back(), 0);
    }

    const long long settleSteps = std::llround(config.settleTime / config.dt);
    for (long long s = 0; s < settleSteps; ++s)
        mj_step(m.get(), d.get());
    mj_forward(m.get(), d.get());
    const Eigen::Vector3d start = meanPosition(m.get(), d.get());

    const auto cpg = makeCpg(CpgKind::Sine, modules, forwardWave(modules));
    ASSERT_TRUE(cpg);
    const double duration = 10.0;
    const long long steps = std::llround(duration / config.dt);
    for (long long s = 0; s < steps; ++s) {
        const auto targets = cpg->targets();
        for (int i = 0; i < modules; ++i)
            d->ctrl[actuator[static_cast<std::size_t>(i)]] = targets[static_cast<std::size_t>(i)];
        mj_step(m.get(), d.get());
        cpg->step(config.dt, {});
    }
    mj_forward(m.get(), d.get());
    const Eigen::Vector3d moved = meanPosition(m.get(), d.get()) - start;
    for (int w = 0; w < mjNWARNING; ++w)
        EXPECT_EQ(d->warning[w].number, 0) << "MuJoCo warning " << w;
    for (int b = 1; b < m->nbody; ++b)
        EXPECT_TRUE(std::isfinite(d->xpos[3 * b]) && d->xpos[3 * b + 2] < 0.5) << "a body flew";

    // Our simulator on the same organism and wave, for the record.
    cpg->reset();
    SimOptions options;
    options.duration = duration;
    const SimResult ours = Simulator(organism, config).run(*cpg, options);
    Eigen::Vector3d oursMoved = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < ours.startCentres.size(); ++i)
        oursMoved += (ours.endCentres[i] - ours.startCentres[i]) / double(ours.startCentres.size());
    std::printf("[ mujoco   ] snake5 forward wave, %g s: dx %.4f m in MuJoCo %d.%d.%d, %.4f m in LocoStudio's ODE "
                "simulator; |dy| %.4f m in MuJoCo\n",
                duration, moved.x(), mj_version() / 100, mj_version() / 10 % 10, mj_version() % 10, oursMoved.x(),
                std::fabs(moved.y()));
    EXPECT_GT(moved.x(), 0.1) << "the wave moves the snake forward";
    EXPECT_LT(std::fabs(moved.y()), 0.05) << "a pitching snake goes straight";
}

} // namespace
} // namespace loco
