// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <vector>

namespace loco {

// Measured by the simulator while it runs (it needs it every step), read
// by fitness through SimResult::headingChange.
// The organism's heading change between two poses: the rotation about z that
// best maps the start module centres onto the current ones (2-D Procrustes
// fit of the centred x-y positions), in (-π, π], counter-clockwise positive.
// Defined for every shape, also when yaw hinges turn modules against each
// other; 0 when the start centres coincide.
double headingBetween(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &current);

// Adds the wrapped step from `previous` to `wrapped` to an unwrapped angle.
double unwrapAngle(double unwrappedPrevious, double wrapped);

} // namespace loco
