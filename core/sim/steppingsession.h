// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurescenario.h"
#include "modulescales.h"
#include "odeworld.h"
#include "plausibilityguard.h"
#include "robotmodel.h"
#include "robotplant.h"
#include "simconfig.h"

#include <Eigen/Core>

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace loco {

// The ODE robot plant: a simulation stepped one physics step at a time with
// targets handed in from outside (a robot emulator fed by a network link),
// where Simulator::run owns the loop and its CPG. Same world, motor model and
// plausibility guard as Simulator; no settle phase (the robot is already
// standing when commands come). Failures may change between steps; per-module
// scales (modulescales.h) make one robot's modules differ.
class SteppingSession final : public RobotPlant
{
public:
    SteppingSession(const Organism &organism, const SimConfig &config, const FailureScenario &failures = {},
                    const ModuleScales &scales = {});
    ~SteppingSession() override;
    SteppingSession(const SteppingSession &) = delete;
    SteppingSession &operator=(const SteppingSession &) = delete;

    void reset() override;
    // One step of config().dt towards `targets` (rad, one per module). After
    // an implausible state the world is rebuilt in the start pose and the
    // reason kept in lastProblem().
    void step(std::span<const double> targets) override;
    void setFailures(const FailureScenario &failures) override;

    const std::vector<double> &angles() const override { return m_angles; }
    const std::vector<double> &rates() const override { return m_rates; }
    PlantPose pose() const override;
    double dt() const override { return m_config.dt; }
    int moduleCount() const override { return m_model.moduleCount(); }
    const std::string &lastProblem() const override { return m_problem; }
    int resets() const override { return m_resets; }

    double time() const { return m_time; }
    long long steps() const { return m_steps; }
    const SimConfig &config() const { return m_config; }
    const OdeWorld &world() const { return *m_world; }

private:
    void readAngles();
    std::vector<Eigen::Vector3d> centres() const;

    RobotModel m_model;
    SimConfig m_config;
    ModuleScales m_scales;
    std::vector<ModuleFailure> m_failures;
    std::unique_ptr<OdeWorld> m_world;
    PlausibilityGuard m_guard;
    std::vector<double> m_angles;
    std::vector<double> m_rates;
    std::vector<Eigen::Vector3d> m_restCentres;
    double m_time = 0;
    long long m_steps = 0;
    std::string m_problem;
    int m_resets = 0;
};

} // namespace loco
