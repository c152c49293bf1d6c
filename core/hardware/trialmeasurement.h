// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "posesample.h"
#include "result.h"

#include "fitness/task.h"

#include <cstddef>
#include <span>

namespace loco {

// How the robot moved during a trial, from its tracker.
struct TrialMotion
{
    double dx = 0;       // m
    double dy = 0;       // m
    double dheading = 0; // rad, unwrapped over the trace, counter-clockwise positive
    double startTime = 0; // s, robot time the motion is measured from ...
    double endTime = 0;   // ... and to
    std::size_t samples = 0; // tracker samples within [startTime, endTime]

    Motion toMotion() const { return Motion{dx, dy, dheading}; }
};

// What a trace must hold to be trusted.
struct TrialMeasureLimits
{
    std::size_t minSamples = 10;  // within the window
    double maxGap = 0.25;         // s between neighbouring samples, and at either end
};

// The motion between robot times `startTime` and `endTime` from a pose
// trace sorted by time: the pose at each end linearly interpolated between
// the samples around it (a tracker at 50 Hz need not sample the start
// instant), the heading unwrapped sample by sample so a turn past ±π counts
// whole. An error (of no file, naming the times) when the window holds
// fewer than `minSamples` samples or the trace has a gap above `maxGap`
// in it or at its ends.
Result<TrialMotion> measureTrial(std::span<const PoseSample> poses, double startTime, double endTime,
                                 const TrialMeasureLimits &limits = {});

// The fitness the simulator would give that motion (core/fitness,
// distance in module lengths of `moduleLength` m).
double trialFitness(const TrialMotion &motion, Task task, const FitnessWeights &weights, double moduleLength);

} // namespace loco
