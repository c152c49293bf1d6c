// SPDX-License-Identifier: GPL-3.0-or-later
#include "bestsofarspread.h"

#include "statistics.h"

#include <algorithm>

namespace loco {

std::vector<SpreadPoint> bestSoFarSpread(const std::vector<BestCurve> &curves)
{
    std::vector<double> xs;
    for (const BestCurve &c : curves)
        for (const auto &point : c)
            xs.push_back(point.first);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

    std::vector<SpreadPoint> spread;
    std::vector<double> values;
    for (const double x : xs) {
        values.clear();
        for (const BestCurve &c : curves) {
            if (c.empty() || c.front().first > x || c.back().first < x)
                continue; // not started yet at x, or never got this far
            const auto after = std::upper_bound(c.begin(), c.end(), x,
                                                [](double v, const std::pair<double, double> &p) { return v < p.first; });
            values.push_back(std::prev(after)->second);
        }
        if (values.empty())
            continue;
        spread.push_back({x, stats::quantile(values, 0.25), stats::quantile(values, 0.5), stats::quantile(values, 0.75),
                          static_cast<int>(values.size())});
    }
    return spread;
}

} // namespace loco
