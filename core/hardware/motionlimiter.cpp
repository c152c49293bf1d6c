// SPDX-License-Identifier: GPL-3.0-or-later
#include "motionlimiter.h"

#include <algorithm>
#include <cmath>

namespace loco {

MotionLimiter::MotionLimiter(int moduleCount, double hingeLimit, double maxSlew)
    : m_limit(hingeLimit), m_slew(maxSlew), m_commands(static_cast<std::size_t>(std::max(0, moduleCount)), 0.0),
      m_clamped(m_commands.size(), false)
{
}

const std::vector<bool> &MotionLimiter::apply(std::span<const double> targets, double dt)
{
    const double step = m_slew * std::max(0.0, dt);
    for (std::size_t i = 0; i < m_commands.size(); ++i) {
        double t = i < targets.size() ? targets[i] : m_commands[i];
        if (!std::isfinite(t))
            t = m_commands[i]; // a NaN never reaches a motor
        const double clamped = std::clamp(t, -m_limit, m_limit);
        m_clamped[i] = clamped != t;
        m_commands[i] = std::clamp(clamped, m_commands[i] - step, m_commands[i] + step);
    }
    return m_clamped;
}

void MotionLimiter::hold(std::span<const double> angles)
{
    for (std::size_t i = 0; i < m_commands.size() && i < angles.size(); ++i)
        m_commands[i] = std::clamp(angles[i], -m_limit, m_limit);
}

} // namespace loco
