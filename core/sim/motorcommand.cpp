// SPDX-License-Identifier: GPL-3.0-or-later
#include "motorcommand.h"

#include <algorithm>

namespace loco {

MotorCommand motorFor(const ModuleFailure &f, double target, double angle, const SimConfig &c, double gainScale,
                      double torqueScale)
{
    // × 1 is exact: an unscaled module moves as before to the last bit.
    const double torqueLimit = c.torqueLimit * torqueScale;
    double torque = torqueLimit;
    double gain = c.gain * gainScale;
    switch (f.health) {
    case ModuleHealth::Healthy: break;
    case ModuleHealth::Stuck:
        target = f.value;
        torque = c.stuckTorque;
        gain = c.stuckGain;
        break;
    case ModuleHealth::Limp: return {0.0, 0.0};
    case ModuleHealth::Weak: torque = torqueLimit * f.value; break;
    }
    const double velocity = std::clamp(gain * (target - angle), -c.maxJointSpeed, c.maxJointSpeed);
    return {velocity, torque};
}

} // namespace loco
