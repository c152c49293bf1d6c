// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace loco::test {

inline Organism robot(const std::string &name)
{
    GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid");
    EXPECT_TRUE(r.ok()) << name;
    return r.organism;
}

inline Organism fromGrid(const std::string &text)
{
    GridParseResult r = parseGrid(text, "test.grid");
    EXPECT_TRUE(r.ok()) << text;
    return r.organism;
}

// The forward travelling wave of `loco gait wave` (kForwardWave).
using loco::forwardWave;

// Module centres of the cross at its start pose, and a rigid motion of
// such centres in the ground plane (heading and motion tests).
inline const std::vector<Eigen::Vector3d> kCrossCentres{
    {0.1, 0, 0.05}, {0, -0.1, 0.05}, {0.1, -0.1, 0.05}, {0.2, -0.1, 0.05}, {0.1, -0.2, 0.05}};

inline std::vector<Eigen::Vector3d> rotated(const std::vector<Eigen::Vector3d> &points, double angle,
                                            const Eigen::Vector3d &shift)
{
    std::vector<Eigen::Vector3d> out;
    for (const auto &p : points)
        out.emplace_back(std::cos(angle) * p.x() - std::sin(angle) * p.y() + shift.x(),
                         std::sin(angle) * p.x() + std::cos(angle) * p.y() + shift.y(), p.z());
    return out;
}

inline const char *const kShippedRobots[] = {"snake3", "snake4", "snake5", "cross", "s-shape", "quadruped", "lizard"};

} // namespace loco::test
