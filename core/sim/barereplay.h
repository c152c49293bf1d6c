// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "robotmodel.h"
#include "simconfig.h"

#include <Eigen/Core>

#include <vector>

namespace loco {

// The benchmark's reference: the same bodies, joints and contacts as a
// Simulator run, stepped by a bare ODE loop that only replays the run's
// recorded motor commands (no CPG, controller, guard or recording).
struct BareReplayResult
{
    long long steps = 0;
    std::vector<Eigen::Vector3d> bodyPositions; // at the end, to prove the motion was the same
};

// Where a step's time goes, summed over a replay (`loco bench sim --profile`).
struct StepProfile
{
    double collideSeconds = 0;  // dSpaceCollide and the contact joints it creates
    double solveSeconds = 0;    // dWorldStep / dWorldQuickStep and emptying the contacts
    long long contacts = 0;     // contact joints, summed over the steps
    long long hingeRows = 0;    // 6 per moving hinge (5 for the joint, 1 for its motor), summed
};

// With `profile`, times the two halves of every step (the clock reads add a
// little to the replay's own time).
BareReplayResult replayBare(const RobotModel &model, const SimConfig &config, const std::vector<double> &motorLog,
                            StepProfile *profile = nullptr);

} // namespace loco
