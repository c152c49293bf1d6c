// SPDX-License-Identifier: GPL-3.0-or-later
#include "sinecpg.h"

#include "contract.h"
#include "parameterlayout.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace loco {

SineCpg::SineCpg(int moduleCount, std::span<const double> parameters)
    : m_moduleCount(moduleCount)
{
    const ParameterLayout layout(CpgKind::Sine, static_cast<std::size_t>(std::max(moduleCount, 0)));
    if (moduleCount < 1 || parameters.size() != layout.size())
        contractViolation("SineCpg: needs 3 parameters per module");
    const auto m = static_cast<std::size_t>(moduleCount);
    m_omega.resize(m);
    m_amplitude.resize(m);
    m_phase.resize(m);
    m_targets.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
        m_omega[i] = 2.0 * std::numbers::pi * parameters[layout.frequency(i)];
        m_amplitude[i] = parameters[layout.amplitude(i)];
        m_phase[i] = parameters[layout.phase(i)];
    }
    updateTargets();
}

void SineCpg::reset()
{
    m_time = 0;
    updateTargets();
}

void SineCpg::step(double dt, std::span<const double> /*measuredAngles*/)
{
    m_time += dt;
    updateTargets();
}

void SineCpg::updateTargets()
{
    for (std::size_t i = 0; i < m_targets.size(); ++i)
        m_targets[i] = m_amplitude[i] * std::sin(m_omega[i] * m_time + m_phase[i]);
}

} // namespace loco
