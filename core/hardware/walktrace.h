// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "sim/failurescenario.h"
#include "sim/robotplant.h"

#include <cstdint>
#include <span>
#include <vector>

namespace loco {

// A failure that strikes the body at a time of the walk (s from its start).
struct TimedFailure
{
    double atSeconds = 0;
    FailureScenario failures;
};

// What a robot's control loop saw while walking: per control period the
// robot time and, per module, the commanded angle (after the motion
// limiter), the measured angle and its rate. The recorded telemetry the
// diagnosis is tested and measured on (docs/protocol.md, "Diagnosis").
struct WalkTrace
{
    int moduleCount = 0;
    std::vector<std::uint64_t> timeUs;
    std::vector<double> commanded; // row-major: period × module
    std::vector<double> angles;
    std::vector<double> rates;

    std::size_t periods() const { return timeUs.size(); }
    std::span<const double> commandedAt(std::size_t i) const { return row(commanded, i); }
    std::span<const double> anglesAt(std::size_t i) const { return row(angles, i); }
    std::span<const double> ratesAt(std::size_t i) const { return row(rates, i); }

private:
    std::span<const double> row(const std::vector<double> &v, std::size_t i) const
    {
        const auto m = static_cast<std::size_t>(moduleCount);
        return std::span<const double>(v).subspan(i * m, m);
    }
};

// Walks `plant` from its rest pose for `seconds` with `gait`'s CPG through
// the robot's motion limiter, as the robot's control loop does, changing
// the plant's failures (the physical truth) when each of `failures` strikes
// (they replace one another, in time order). Empty trace when the gait
// makes no CPG.
WalkTrace recordWalk(RobotPlant &plant, const Gait &gait, double seconds, std::span<const TimedFailure> failures,
                     double hingeLimit = 1.5707963267948966, double maxSlew = 3.0);

} // namespace loco
