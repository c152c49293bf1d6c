// SPDX-License-Identifier: GPL-3.0-or-later
#include "steppingsession.h"

#include "heading.h"
#include "motorcommand.h"

#include <algorithm>
#include <cmath>

namespace loco {

SteppingSession::SteppingSession(const Organism &organism, const SimConfig &config, const FailureScenario &failures,
                                 const ModuleScales &scales)
    : m_model(buildRobotModel(organism, config.moduleSize)), m_config(config), m_scales(scales),
      m_world(std::make_unique<OdeWorld>(m_model, m_config, m_scales.mass)), m_guard(m_config),
      m_angles(static_cast<std::size_t>(m_model.moduleCount()), 0.0),
      m_rates(static_cast<std::size_t>(m_model.moduleCount()), 0.0)
{
    setFailures(failures);
    readAngles();
    m_restCentres = centres();
}

SteppingSession::~SteppingSession() = default;

void SteppingSession::reset()
{
    m_world = std::make_unique<OdeWorld>(m_model, m_config, m_scales.mass);
    m_time = 0;
    m_steps = 0;
    readAngles();
}

void SteppingSession::setFailures(const FailureScenario &failures)
{
    m_failures.clear();
    for (int id = 1; id <= m_model.moduleCount(); ++id)
        m_failures.push_back(failures.failure(id));
}

void SteppingSession::readAngles()
{
    for (int i = 0; i < m_model.moduleCount(); ++i) {
        m_angles[static_cast<std::size_t>(i)] = m_world->hingeAngle(i);
        m_rates[static_cast<std::size_t>(i)] = m_world->hingeRate(i);
    }
}

std::vector<Eigen::Vector3d> SteppingSession::centres() const
{
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < m_model.moduleCount(); ++i)
        out.push_back(m_world->moduleCentre(i));
    return out;
}

PlantPose SteppingSession::pose() const
{
    const std::vector<Eigen::Vector3d> now = centres();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &c : now)
        mean += c / double(now.size());
    return {mean.x(), mean.y(), headingBetween(m_restCentres, now)};
}

void SteppingSession::step(std::span<const double> targets)
{
    const SimConfig &c = m_config;
    for (int i = 0; i < m_model.moduleCount(); ++i) {
        const auto k = static_cast<std::size_t>(i);
        const MotorCommand motor = motorFor(m_failures[k], k < targets.size() ? targets[k] : 0.0, m_angles[k], c,
                                            ModuleScales::of(m_scales.gain, i), ModuleScales::of(m_scales.torque, i));
        m_world->setMotor(i, motor.velocity, motor.torque);
    }
    m_world->step();
    ++m_steps;
    m_time += c.dt;
    std::string problem = m_guard.check(*m_world);
    if (!problem.empty()) {
        m_problem = std::move(problem);
        ++m_resets;
        m_world = std::make_unique<OdeWorld>(m_model, m_config, m_scales.mass);
    }
    readAngles();
}

} // namespace loco
