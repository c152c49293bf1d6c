// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/organism.h"
#include "sim/simconfig.h"

#include <string>

namespace loco {

// The organism as a URDF robot (docs/export.md): the bodies the simulator
// builds (core/sim/robotmodel.h), one link per module half, a revolute
// joint per module hinge, fixed joints for docks along a spanning tree of
// the dock graph (URDF is a tree; loop-closing docks are listed in a comment
// and left out), and a massless base_link on the ground at the grid origin.
// Sizes, masses, joint limits, effort and velocity come from `config`.
std::string organismToUrdf(const Organism &organism, const SimConfig &config = {});

} // namespace loco
