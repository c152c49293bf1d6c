// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "organism/organism.h"

#include <Eigen/Core>

#include <vector>

namespace loco {

// Hand-made gaits any shape can start a search from (docs/gaits.md), as
// parameter vectors of `kind` inside its box: travelling waves with
// c = -2, -3, -4 and their mirrors c = 2, 3, 4, each twice —
//  - along the modules' reading order (the thesis's wave, 2.2.1), and
//  - along the motion axis: module i's phase is pi/c times its column, plus
//    pi for a head pointing west (its positive angle bends the other way)
//    and +-pi/2 for modules pitching across the axis (legs and arms: the
//    two sides in antiphase, so opposite legs step in pairs).
// Amplitude and frequency at 90 % of their bounds, so a start is inside the
// box; the nonlinear kinds' couplings are zero.
std::vector<Eigen::VectorXd> structuredStarts(const Organism &organism, CpgKind kind);

} // namespace loco
