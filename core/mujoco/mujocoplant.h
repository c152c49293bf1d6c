// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "mujocomodel.h"

#include "organism/organism.h"
#include "sim/failurescenario.h"
#include "sim/modulescales.h"
#include "sim/robotmodel.h"
#include "sim/robotplant.h"
#include "sim/simconfig.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// The MuJoCo robot plant: the organism as the MJCF `loco export mjcf` writes
// (core/export/mjcfwriter.h), one mj_step per step. The MJCF's position
// servos take the targets; per-module scales and failures set each servo's
// gain, force range and each module's mass on the compiled model, and
// `servoKv` (N·m·s/rad) replaces the servos' damping kv (the stiffness
// follows as gain × kv). The plausibility guard's limits of the SimConfig
// reset it as they reset the ODE plant.
class MujocoPlant final : public RobotPlant
{
public:
    static Result<std::unique_ptr<MujocoPlant>> create(const Organism &organism, const SimConfig &config,
                                                       const FailureScenario &failures = {},
                                                       const ModuleScales &scales = {},
                                                       std::optional<double> servoKv = std::nullopt);

    void reset() override;
    void step(std::span<const double> targets) override;
    void setFailures(const FailureScenario &failures) override;

    const std::vector<double> &angles() const override { return m_angles; }
    const std::vector<double> &rates() const override { return m_rates; }
    PlantPose pose() const override;
    double dt() const override { return m_config.dt; }
    int moduleCount() const override { return static_cast<int>(m_modules.size()); }
    const std::string &lastProblem() const override { return m_problem; }
    int resets() const override { return m_resets; }

    const mjModel &model() const { return *m_model; }
    const mjData &data() const { return *m_data; }
    // The servo damping kv in use (N·m·s/rad).
    double servoKv() const { return m_kv; }

private:
    struct Module
    {
        int actuator = -1;     // -1: a hinge a loop locks, or one that closes a loop off any joint's line
        int qpos = -1;         // of the joint its servo turns
        int dof = -1;
        double gear = 1;       // the module's angle is gear × that joint's
        int bodyHalf = -1;     // body id of the module's body half
        int headHalf = -1;
        bool locked = false;
        Eigen::Vector3d axis = Eigen::Vector3d::Zero(); // at rest, in the world
        Eigen::Vector3d centreInBody = Eigen::Vector3d::Zero(); // the module centre in that body's frame
    };

    MujocoPlant(MjModelPtr model, const Organism &organism, const SimConfig &config, const ModuleScales &scales,
                std::optional<double> servoKv);
    void configureServos();
    void readState();
    double relativeAngle(const Module &module) const;
    std::vector<Eigen::Vector3d> centres() const;
    std::string implausible() const;

    MjModelPtr m_model;
    MjDataPtr m_data;
    SimConfig m_config;
    ModuleScales m_scales;
    std::vector<ModuleFailure> m_failures;
    double m_kv = 0;
    std::vector<Module> m_modules;
    std::vector<double> m_angles;
    std::vector<double> m_rates;
    std::vector<Eigen::Vector3d> m_restCentres;
    std::string m_problem;
    int m_resets = 0;
};

} // namespace loco
