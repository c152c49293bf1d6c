// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/statistics.h"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace loco::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> sorted(std::span<const double> sample)
{
    std::vector<double> values(sample.begin(), sample.end());
    std::sort(values.begin(), values.end());
    return values;
}

double sortedQuantile(const std::vector<double> &values, double p)
{
    if (values.empty())
        return kNaN;
    const double h = (static_cast<double>(values.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

} // namespace

double mean(std::span<const double> sample)
{
    if (sample.empty())
        return kNaN;
    double sum = 0;
    for (double x : sample)
        sum += x;
    return sum / static_cast<double>(sample.size());
}

double sampleVariance(std::span<const double> sample)
{
    if (sample.size() < 2)
        return kNaN;
    // Two passes: the one-pass formula loses digits when fitness values are
    // large compared with their spread.
    const double m = mean(sample);
    double sum = 0;
    for (double x : sample)
        sum += (x - m) * (x - m);
    return sum / static_cast<double>(sample.size() - 1);
}

double sampleStdDev(std::span<const double> sample)
{
    return std::sqrt(sampleVariance(sample));
}

double quantile(std::span<const double> sample, double p)
{
    return sortedQuantile(sorted(sample), p);
}

double median(std::span<const double> sample)
{
    return quantile(sample, 0.5);
}

BoxSummary boxSummary(std::span<const double> sample)
{
    BoxSummary box;
    const std::vector<double> values = sorted(sample);
    box.n = static_cast<int>(values.size());
    if (values.empty()) {
        box.minimum = box.lowerQuartile = box.median = box.upperQuartile = box.maximum = kNaN;
        box.lowerWhisker = box.upperWhisker = kNaN;
        return box;
    }
    box.minimum = values.front();
    box.maximum = values.back();
    box.lowerQuartile = sortedQuantile(values, 0.25);
    box.median = sortedQuantile(values, 0.5);
    box.upperQuartile = sortedQuantile(values, 0.75);
    const double reach = 1.5 * (box.upperQuartile - box.lowerQuartile);
    box.lowerWhisker = *std::lower_bound(values.begin(), values.end(), box.lowerQuartile - reach);
    box.upperWhisker = *std::prev(std::upper_bound(values.begin(), values.end(), box.upperQuartile + reach));
    for (double x : values) {
        if (x < box.lowerWhisker || x > box.upperWhisker)
            box.outliers.push_back(x);
    }
    return box;
}

double studentTTwoSidedP(double t, double df)
{
    if (std::isnan(t) || !(df > 0))
        return kNaN;
    if (std::isinf(t))
        return 0.0;
    const boost::math::students_t distribution(df);
    // cdf(complement(...)) keeps precision in the far tail, where 1 - cdf
    // would round to 0.
    return std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(distribution, std::fabs(t))));
}

WelchResult welchTTest(std::span<const double> a, std::span<const double> b)
{
    WelchResult result;
    if (a.size() < 2 || b.size() < 2) {
        result.t = result.df = result.pValue = kNaN;
        return result;
    }
    const double na = static_cast<double>(a.size());
    const double nb = static_cast<double>(b.size());
    const double sa = sampleVariance(a) / na; // squared standard errors
    const double sb = sampleVariance(b) / nb;
    const double difference = mean(a) - mean(b);
    const double se2 = sa + sb;
    if (se2 == 0) {
        // Two constant samples: identical or certainly different.
        result.df = na + nb - 2;
        if (difference == 0) {
            result.t = 0;
            result.pValue = 1;
        } else {
            result.t = std::copysign(std::numeric_limits<double>::infinity(), difference);
            result.pValue = 0;
        }
        return result;
    }
    result.t = difference / std::sqrt(se2);
    result.df = se2 * se2 / (sa * sa / (na - 1) + sb * sb / (nb - 1));
    result.pValue = studentTTwoSidedP(result.t, result.df);
    return result;
}

} // namespace loco::stats
