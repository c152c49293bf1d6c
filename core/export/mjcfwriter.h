// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/organism.h"
#include "sim/simconfig.h"

#include <string>

namespace loco {

// The organism as a MuJoCo MJCF model that simulates as it is
// (docs/export.md): the URDF's bodies and hinges (core/export/bodytree.h)
// under a free-floating root on a ground plane, one position servo per
// hinge with the simulator's gain and torque limit, its friction, gravity
// and time step. Loop-closing docks are weld equalities.
std::string organismToMjcf(const Organism &organism, const SimConfig &config = {});

// The servos' damping kv (N·m·s/rad): the full torque at a velocity error of
// maxJointSpeed. Their stiffness is gain × kv.
double mjcfServoDamping(const SimConfig &config);

} // namespace loco
