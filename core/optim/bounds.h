// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

namespace loco {

// The search box: every optimizer keeps its candidates inside it.
struct Bounds
{
    Eigen::VectorXd lower;
    Eigen::VectorXd upper;

    int dimension() const { return static_cast<int>(lower.size()); }
    Eigen::VectorXd range() const { return upper - lower; }
    Eigen::VectorXd clamp(const Eigen::VectorXd &x) const { return x.cwiseMax(lower).cwiseMin(upper); }
};

} // namespace loco
