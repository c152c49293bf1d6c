// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <vector>

namespace loco {

// The robot's last word on every hinge target, whatever the studio sends:
// clamps to the hinge range and limits how fast the command may change.
class MotionLimiter final
{
public:
    MotionLimiter(int moduleCount, double hingeLimit, double maxSlew);

    // Moves the commands towards `targets` by at most maxSlew·dt; returns
    // which modules were clamped to the range this call.
    const std::vector<bool> &apply(std::span<const double> targets, double dt);
    // Sets the commands without slew (emergency hold on the actual angles).
    void hold(std::span<const double> angles);

    const std::vector<double> &commands() const { return m_commands; }
    double hingeLimit() const { return m_limit; }
    double maxSlew() const { return m_slew; }

private:
    double m_limit;
    double m_slew;
    std::vector<double> m_commands;
    std::vector<bool> m_clamped;
};

} // namespace loco
