// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurescenario.h"
#include "odeworld.h"
#include "plausibilityguard.h"
#include "robotmodel.h"
#include "simconfig.h"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace loco {

// A simulation stepped one physics step at a time with targets handed in
// from outside (a robot emulator fed by a network link), where
// Simulator::run owns the loop and its CPG. Same world, motor model and
// plausibility guard as Simulator; no settle phase (the robot is already
// standing when commands come). Failures may change between steps.
class SteppingSession final
{
public:
    SteppingSession(const Organism &organism, const SimConfig &config, const FailureScenario &failures = {});
    ~SteppingSession();
    SteppingSession(const SteppingSession &) = delete;
    SteppingSession &operator=(const SteppingSession &) = delete;

    // One step of config().dt towards `targets` (rad, one per module). After
    // an implausible state the world is rebuilt in the start pose and the
    // reason kept in lastProblem().
    void step(std::span<const double> targets);
    void setFailures(const FailureScenario &failures);

    const std::vector<double> &angles() const { return m_angles; }
    double time() const { return m_time; }
    long long steps() const { return m_steps; }
    const std::string &lastProblem() const { return m_problem; }
    int resets() const { return m_resets; }
    const SimConfig &config() const { return m_config; }
    const OdeWorld &world() const { return *m_world; }

private:
    void readAngles();

    RobotModel m_model;
    SimConfig m_config;
    std::vector<ModuleFailure> m_failures;
    std::unique_ptr<OdeWorld> m_world;
    PlausibilityGuard m_guard;
    std::vector<double> m_angles;
    double m_time = 0;
    long long m_steps = 0;
    std::string m_problem;
    int m_resets = 0;
};

} // namespace loco
