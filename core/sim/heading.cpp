// SPDX-License-Identifier: GPL-3.0-or-later
#include "heading.h"

#include <cmath>

namespace loco {

double headingBetween(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &current)
{
    const std::size_t n = std::min(start.size(), current.size());
    if (n == 0)
        return 0.0;
    Eigen::Vector2d c0 = Eigen::Vector2d::Zero(), c1 = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        c0 += start[i].head<2>();
        c1 += current[i].head<2>();
    }
    c0 /= double(n);
    c1 /= double(n);
    double dotSum = 0, crossSum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = start[i].head<2>() - c0;
        const Eigen::Vector2d b = current[i].head<2>() - c1;
        dotSum += a.dot(b);
        crossSum += a.x() * b.y() - a.y() * b.x();
    }
    if (dotSum == 0 && crossSum == 0)
        return 0.0;
    return std::atan2(crossSum, dotSum);
}

double unwrapAngle(double unwrappedPrevious, double wrapped)
{
    double delta = wrapped - std::remainder(unwrappedPrevious, 2 * M_PI);
    delta = std::remainder(delta, 2 * M_PI);
    return unwrappedPrevious + delta;
}

} // namespace loco
