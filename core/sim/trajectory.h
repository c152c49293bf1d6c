// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <string>
#include <vector>

namespace loco {

// What a simulation recorded: per sample, every rigid body's pose and every
// hinge's target and actual angle.
struct TrajectorySample
{
    double time = 0;                                  // s since the gait started
    std::vector<std::array<double, 7>> bodies;        // x y z qw qx qy qz
    std::vector<double> targets;                      // rad, per module
    std::vector<double> angles;                       // rad, per module
};

struct Trajectory
{
    std::vector<TrajectorySample> samples;

    bool empty() const { return samples.empty(); }
    // One row per sample: time, body<k>_{x,y,z,qw,qx,qy,qz}..., target<i>..., angle<i>...
    std::string toCsv() const;
};

} // namespace loco
