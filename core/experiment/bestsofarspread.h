// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The spread of repeated runs of one setting: at each number of true
// evaluations, the median and quartiles of the runs' best fitness so far.
// Plain C++: the studio's progress plot draws it, tests check it alone.

#include <utility>
#include <vector>

namespace loco {

struct SpreadPoint
{
    double x = 0;               // true evaluations
    double lowerQuartile = 0;   // quantile 0.25 (type 7, as the study report)
    double median = 0;
    double upperQuartile = 0;   // quantile 0.75
    int runs = 0;               // runs that have come this far
};

// One run's curve: (true evaluations, best fitness so far) with x ascending.
using BestCurve = std::vector<std::pair<double, double>>;

// At every x where one of the curves has a point: the quartiles over the
// runs that have reached x (a run's value there is its last point at or
// before x; a run counts up to its last point, so one still in flight does
// not end the band early; a finished run shorter than the others leaves it
// where it ended). x values no run covers are left out.
std::vector<SpreadPoint> bestSoFarSpread(const std::vector<BestCurve> &curves);

} // namespace loco
