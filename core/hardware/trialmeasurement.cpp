// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialmeasurement.h"

#include "sim/heading.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace loco {

namespace {

std::string seconds(double t)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3f s", t);
    return text;
}

struct Unwrapped
{
    double t, x, y, heading;
};

// The pose at time t between samples a and b (a.t <= t <= b.t).
Unwrapped between(const Unwrapped &a, const Unwrapped &b, double t)
{
    if (b.t <= a.t)
        return a;
    const double w = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
    return {t, a.x + w * (b.x - a.x), a.y + w * (b.y - a.y), a.heading + w * (b.heading - a.heading)};
}

// The pose at time t: interpolated inside the trace, the nearest end sample
// outside it (the caller checked it lies within the allowed gap).
Unwrapped poseAt(const std::vector<Unwrapped> &trace, double t)
{
    if (t <= trace.front().t)
        return trace.front();
    if (t >= trace.back().t)
        return trace.back();
    std::size_t hi = 1;
    while (trace[hi].t < t)
        ++hi;
    return between(trace[hi - 1], trace[hi], t);
}

} // namespace

Result<TrialMotion> measureTrial(std::span<const PoseSample> poses, double startTime, double endTime,
                                 const TrialMeasureLimits &limits)
{
    const std::string window = "the trial from " + seconds(startTime) + " to " + seconds(endTime);
    if (!(endTime > startTime))
        return plainError(window + ": the end must come after the start");
    // Samples that matter: the window, and one either side of it to interpolate from.
    std::vector<Unwrapped> trace;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const PoseSample &s = poses[i];
        if (i > 0 && s.t < poses[i - 1].t)
            return plainError(window + ": pose samples out of time order at " + seconds(s.t));
        const bool before = i + 1 < poses.size() && poses[i + 1].t < startTime;
        if (before)
            continue;
        const double heading = trace.empty() ? s.heading : unwrapAngle(trace.back().heading, s.heading);
        trace.push_back({s.t, s.x, s.y, heading});
        if (s.t >= startTime && s.t <= endTime)
            ++inside;
        if (s.t > endTime)
            break;
    }
    if (inside < limits.minSamples)
        return plainError(window + ": " + std::to_string(inside) + " pose sample" + (inside == 1 ? "" : "s") +
                          " in it; at least " + std::to_string(limits.minSamples) + " needed (is the tracker running?)");
    if (trace.front().t > startTime + limits.maxGap)
        return plainError(window + ": no pose until " + seconds(trace.front().t) + ", a gap of " +
                          seconds(trace.front().t - startTime) + " after the start");
    if (trace.back().t < endTime - limits.maxGap)
        return plainError(window + ": no pose after " + seconds(trace.back().t) + ", a gap of " +
                          seconds(endTime - trace.back().t) + " before the end");
    for (std::size_t i = 1; i < trace.size(); ++i) {
        const double gap = trace[i].t - trace[i - 1].t;
        const bool matters = trace[i].t > startTime && trace[i - 1].t < endTime;
        if (matters && gap > limits.maxGap)
            return plainError(window + ": no pose from " + seconds(trace[i - 1].t) + " to " + seconds(trace[i].t) +
                              ", a gap of " + seconds(gap) + " (limit " + seconds(limits.maxGap) + ")");
    }
    const Unwrapped a = poseAt(trace, startTime);
    const Unwrapped b = poseAt(trace, endTime);
    TrialMotion m;
    m.dx = b.x - a.x;
    m.dy = b.y - a.y;
    m.dheading = b.heading - a.heading;
    m.startTime = startTime;
    m.endTime = endTime;
    m.samples = inside;
    return m;
}

double trialFitness(const TrialMotion &motion, Task task, const FitnessWeights &weights, double moduleLength)
{
    return taskFitness(task, motion.toMotion(), weights, moduleLength);
}

} // namespace loco
