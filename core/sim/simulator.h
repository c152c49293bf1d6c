// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpg.h"
#include "failurescenario.h"
#include "modulescales.h"
#include "robotmodel.h"
#include "simconfig.h"
#include "trajectory.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace loco {

struct SimOptions
{
    double duration = 10.0;   // s of gait after the settle phase
    bool record = false;      // fill SimResult::trajectory
    int recordEvery = 1;      // steps between trajectory samples
    // Called every `observeEvery` steps with the current world (live views);
    // returning false stops the run early.
    std::function<bool(const WorldSnapshot &)> observer;
    int observeEvery = 1;
    // When set, receives every step's motor command per hinge (velocity,
    // torque), so a benchmark can replay the same motion in a bare ODE loop.
    std::vector<double> *motorLog = nullptr;
};

struct SimResult
{
    std::vector<Eigen::Vector3d> startCentres; // module centres when the gait starts
    std::vector<Eigen::Vector3d> endCentres;   // ... when it ends (or the run stopped)
    double headingChange = 0;  // rad, unwrapped, counter-clockwise positive (docs/simulation.md)
    bool unstable = false;
    std::string unstableReason;
    double simulatedTime = 0;  // s of gait simulated
    long long steps = 0;       // physics steps including the settle phase
    bool stoppedByObserver = false;
    std::vector<Eigen::Vector3d> endBodyPositions; // every rigid part, at the end
    Trajectory trajectory;
};

// Simulates one organism under one failure scenario. Each run() builds a
// fresh ODE world, so runs are independent and, for the same inputs,
// bit-identical in any thread.
class Simulator final
{
public:
    // `scales`: how each module differs from the config's (modulescales.h);
    // all 1 (empty) simulates exactly as without.
    Simulator(const Organism &organism, const SimConfig &config, const FailureScenario &failures = {},
              const ModuleScales &scales = {});

    SimResult run(Cpg &cpg, const SimOptions &options) const;

    const RobotModel &model() const { return m_model; }
    const SimConfig &config() const { return m_config; }
    const FailureScenario &failures() const { return m_failures; }

private:
    RobotModel m_model;
    SimConfig m_config;
    FailureScenario m_failures;
    ModuleScales m_scales;
    std::vector<ModuleHealth> m_health;
};

} // namespace loco
