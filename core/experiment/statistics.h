// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Descriptive statistics and Welch's t-test for the study report. Plain C++:
// no Qt, so the numbers can be checked in isolation.

#include <span>
#include <vector>

namespace loco::stats {

// Arithmetic mean; NaN for an empty sample.
double mean(std::span<const double> sample);

// Unbiased sample variance (divisor n - 1); NaN for fewer than two values.
double sampleVariance(std::span<const double> sample);

// sqrt(sampleVariance).
double sampleStdDev(std::span<const double> sample);

// The p-quantile (0 <= p <= 1) by linear interpolation between order
// statistics, h = (n - 1) p: Hyndman & Fan's type 7, the default of R and
// NumPy. NaN for an empty sample. The sample need not be sorted.
double quantile(std::span<const double> sample, double p);

// quantile(sample, 0.5).
double median(std::span<const double> sample);

// A box plot's five numbers plus the data's extremes. Whiskers follow Tukey:
// the most extreme data still within 1.5 IQR of the box.
struct BoxSummary
{
    int n = 0;
    double minimum = 0;
    double lowerQuartile = 0; // quantile 0.25, type 7
    double median = 0;
    double upperQuartile = 0; // quantile 0.75, type 7
    double maximum = 0;
    double lowerWhisker = 0;
    double upperWhisker = 0;
    std::vector<double> outliers; // the data beyond the whiskers, ascending
};

// The box summary of a non-empty sample (n = 0 and NaNs when empty).
BoxSummary boxSummary(std::span<const double> sample);

// Welch's unequal-variance two-sample t-test.
struct WelchResult
{
    double t = 0;       // (mean a - mean b) / sqrt(va/na + vb/nb)
    double df = 0;      // Welch–Satterthwaite degrees of freedom
    double pValue = 1;  // two-sided
};

// Welch's t statistic, Welch–Satterthwaite df and the two-sided p-value from
// Student's t distribution (Boost.Math). Each sample needs at least two
// values, else all three are NaN. When both samples have zero variance the
// test degenerates: p = 1 if the means are equal, else p = 0 (t = ±inf).
WelchResult welchTTest(std::span<const double> a, std::span<const double> b);

// Two-sided p-value of a t statistic with `df` (> 0, may be fractional)
// degrees of freedom: 2 * P(T > |t|).
double studentTTwoSidedP(double t, double df);

} // namespace loco::stats
