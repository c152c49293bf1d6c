// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulator.h"

#include "heading.h"
#include "motorcommand.h"
#include "odeworld.h"
#include "plausibilityguard.h"

#include <algorithm>
#include <cmath>

namespace loco {

Simulator::Simulator(const Organism &organism, const SimConfig &config, const FailureScenario &failures,
                     const ModuleScales &scales)
    : m_model(buildRobotModel(organism, config.moduleSize)), m_config(config), m_failures(failures), m_scales(scales)
{
    for (int id = 1; id <= m_model.moduleCount(); ++id)
        m_health.push_back(m_failures.failure(id).health);
}

namespace {

void recordSample(const OdeWorld &world, double time, const std::vector<double> &targets,
                  const std::vector<double> &angles, Trajectory &trajectory)
{
    TrajectorySample sample;
    sample.time = time;
    for (dBodyID body : world.bodies()) {
        const dReal *p = dBodyGetPosition(body);
        const dReal *q = dBodyGetQuaternion(body);
        sample.bodies.push_back({p[0], p[1], p[2], q[0], q[1], q[2], q[3]});
    }
    sample.targets = targets;
    sample.angles = angles;
    trajectory.samples.push_back(std::move(sample));
}

} // namespace

SimResult Simulator::run(Cpg &cpg, const SimOptions &options) const
{
    SimResult result;
    OdeWorld world(m_model, m_config, m_scales.mass);
    const PlausibilityGuard guard(m_config);
    const int m = m_model.moduleCount();
    const double dt = m_config.dt;
    std::vector<ModuleFailure> failures;
    for (int id = 1; id <= m; ++id)
        failures.push_back(m_failures.failure(id));

    std::vector<double> angles(static_cast<std::size_t>(m), 0.0);
    std::vector<double> targets(static_cast<std::size_t>(m), 0.0);
    std::vector<Eigen::Vector3d> centres(static_cast<std::size_t>(m));
    WorldSnapshot snapshot;
    snapshot.health = m_health;

    auto readAngles = [&] {
        for (int i = 0; i < m; ++i)
            angles[static_cast<std::size_t>(i)] = world.hingeAngle(i);
    };
    auto driveMotors = [&] {
        for (int i = 0; i < m; ++i) {
            const auto k = static_cast<std::size_t>(i);
            const MotorCommand cmd = motorFor(failures[k], targets[k], angles[k], m_config,
                                              ModuleScales::of(m_scales.gain, i), ModuleScales::of(m_scales.torque, i));
            world.setMotor(i, cmd.velocity, cmd.torque);
            if (options.motorLog)
                options.motorLog->insert(options.motorLog->end(), {cmd.velocity, cmd.torque});
        }
    };
    auto readCentres = [&] {
        for (int i = 0; i < m; ++i)
            centres[static_cast<std::size_t>(i)] = world.moduleCentre(i);
    };
    auto stepAndGuard = [&] {
        world.step();
        ++result.steps;
        std::string problem = guard.check(world);
        if (problem.empty())
            return true;
        result.unstable = true;
        result.unstableReason = std::move(problem);
        return false;
    };

    // Settle: the organism rests on the ground with every target at 0, and
    // stuck hinges move to their angles (at most maxJointSpeed, then 10/stuckGain
    // time constants more).
    double stuckTravel = 0;
    for (const ModuleFailure &f : failures)
        if (f.health == ModuleHealth::Stuck && f.value != 0)
            stuckTravel = std::max(stuckTravel, std::fabs(f.value) / m_config.maxJointSpeed + 10 / m_config.stuckGain);
    const long long settleSteps = std::llround((m_config.settleTime + stuckTravel) / dt);
    for (long long s = 0; s < settleSteps; ++s) {
        readAngles();
        driveMotors();
        if (!stepAndGuard())
            break;
    }
    readCentres();
    result.startCentres = centres;

    cpg.reset();
    const long long gaitSteps = std::llround(options.duration / dt);
    double heading = 0;
    long long step = 0;
    for (; step < gaitSteps && !result.unstable; ++step) {
        readAngles();
        const auto cpgTargets = cpg.targets();
        std::copy(cpgTargets.begin(), cpgTargets.end(), targets.begin());
        if (options.record && step % std::max(1, options.recordEvery) == 0)
            recordSample(world, cpg.time(), targets, angles, result.trajectory);
        driveMotors();
        if (!stepAndGuard())
            break;
        cpg.step(dt, angles);
        readCentres();
        heading = unwrapAngle(heading, headingBetween(result.startCentres, centres));
        if (options.observer && step % std::max(1, options.observeEvery) == 0) {
            world.snapshot(snapshot);
            snapshot.time = cpg.time();
            if (!options.observer(snapshot)) {
                result.stoppedByObserver = true;
                ++step;
                break;
            }
        }
    }
    result.simulatedTime = double(step) * dt;
    readCentres();
    result.endCentres = centres;
    result.headingChange = heading;
    for (dBodyID body : world.bodies()) {
        const dReal *p = dBodyGetPosition(body);
        result.endBodyPositions.emplace_back(p[0], p[1], p[2]);
    }
    return result;
}

} // namespace loco
