// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurescenario.h"
#include "simconfig.h"

namespace loco {

// What a module's hinge motor is told in one step.
struct MotorCommand
{
    double velocity = 0;
    double torque = 0;
};

// The module's position controller: velocity = gain × error, capped, with
// the torque its health leaves it (docs/simulation.md). The simulator and the
// robot emulator's stepping session drive every hinge through it. The scales
// are the module's own gain and torque as multiples of the config's
// (modulescales.h); a stuck gearbox holds with stuckTorque whatever they are.
MotorCommand motorFor(const ModuleFailure &failure, double target, double angle, const SimConfig &config,
                      double gainScale = 1.0, double torqueScale = 1.0);

} // namespace loco
