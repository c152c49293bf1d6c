// SPDX-License-Identifier: GPL-3.0-or-later
// Statistics of the study report against values derived independently of
// Boost.Math: closed forms, a t table, and a direct numerical integration of
// Student's t density (composite Simpson rule, 400,000 intervals, in Python
// 3 with math.lgamma) — written here with where each came from.
#include "experiment/bestsofarspread.h"
#include "experiment/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace loco::stats;

namespace {

// Wikipedia, "Welch's t-test", examples 1 and 2 (samples A1, A2): rounded
// results t = -2.46, df = 25.0, p = 0.021 and t = -1.57, df = 9.9, p = 0.149;
// the full digits below come from the Simpson integration above.
const std::vector<double> kA1{27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1, 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
const std::vector<double> kA2{27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0, 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
const std::vector<double> kB1{17.2, 20.9, 22.6, 18.1, 21.7, 21.4, 23.5, 24.2, 14.7, 21.8};
const std::vector<double> kB2{21.5, 22.8, 21.0, 23.0, 21.6, 23.6, 22.5, 20.7, 23.4, 21.8,
                              20.7, 21.7, 21.5, 22.5, 23.6, 21.5, 22.5, 23.5, 21.5, 21.8};

} // namespace

TEST(Descriptive, MeanAndSampleVariance)
{
    const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
    EXPECT_DOUBLE_EQ(mean(x), 5.0);
    EXPECT_DOUBLE_EQ(sampleVariance(x), 32.0 / 7.0); // sum of squares 32, n - 1 = 7
    EXPECT_DOUBLE_EQ(sampleStdDev(x), std::sqrt(32.0 / 7.0));
    EXPECT_TRUE(std::isnan(mean(std::vector<double>{})));
    EXPECT_TRUE(std::isnan(sampleVariance(std::vector<double>{1.0})));
}

TEST(Descriptive, VarianceKeepsDigitsOfLargeValues)
{
    const std::vector<double> x{1e9 + 4, 1e9 + 7, 1e9 + 13, 1e9 + 16};
    EXPECT_DOUBLE_EQ(sampleVariance(x), 30.0); // as for {4, 7, 13, 16}
}

TEST(Quantiles, Type7LikeRAndNumPy)
{
    // R: quantile(c(1,2,3,4)) -> 1.75 2.5 3.25; quantile(c(3,1,2), .25) -> 1.5
    const std::vector<double> four{4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(quantile(four, 0.25), 1.75);
    EXPECT_DOUBLE_EQ(median(four), 2.5);
    EXPECT_DOUBLE_EQ(quantile(four, 0.75), 3.25);
    EXPECT_DOUBLE_EQ(quantile(four, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(quantile(four, 1.0), 4.0);
    EXPECT_DOUBLE_EQ(quantile(std::vector<double>{3, 1, 2}, 0.25), 1.5);
    EXPECT_DOUBLE_EQ(median(std::vector<double>{5}), 5.0);
    EXPECT_TRUE(std::isnan(median(std::vector<double>{})));
}

TEST(Quantiles, BoxSummaryWithTukeyWhiskers)
{
    // Type 7 of 1..6 plus an outlier 100: q1 = 2.5, q3 = 5.5, IQR 3, upper
    // fence 10, so the upper whisker stops at 6 and 100 is an outlier.
    const std::vector<double> x{1, 2, 3, 4, 5, 6, 100};
    const BoxSummary box = boxSummary(x);
    EXPECT_EQ(box.n, 7);
    EXPECT_DOUBLE_EQ(box.lowerQuartile, 2.5);
    EXPECT_DOUBLE_EQ(box.median, 4.0);
    EXPECT_DOUBLE_EQ(box.upperQuartile, 5.5);
    EXPECT_DOUBLE_EQ(box.lowerWhisker, 1.0);
    EXPECT_DOUBLE_EQ(box.upperWhisker, 6.0);
    EXPECT_DOUBLE_EQ(box.maximum, 100.0);
    EXPECT_EQ(box.outliers, std::vector<double>{100.0});
    EXPECT_EQ(boxSummary(std::vector<double>{}).n, 0);
}

TEST(StudentT, ClosedFormsAndTable)
{
    // df = 1 is Cauchy: p = 1 - (2/pi) atan|t|.
    EXPECT_NEAR(studentTTwoSidedP(1.0, 1.0), 0.5, 1e-12);
    EXPECT_NEAR(studentTTwoSidedP(3.0, 1.0), 1.0 - 2.0 / std::numbers::pi * std::atan(3.0), 1e-12);
    // df = 2: p = 1 - |t| / sqrt(2 + t^2).
    EXPECT_NEAR(studentTTwoSidedP(-1.5, 2.0), 1.0 - 1.5 / std::sqrt(2.0 + 2.25), 1e-12);
    // t table: the two-sided 5 % critical value for 10 df is 2.228;
    // Simpson integration: p = 0.0500117718171302.
    EXPECT_NEAR(studentTTwoSidedP(2.228, 10.0), 0.0500117718171302, 1e-9);
    // Fractional df, as Welch produces. Simpson integration: 0.266668922793240.
    EXPECT_NEAR(studentTTwoSidedP(1.2, 7.5), 0.266668922793240, 1e-9);
    EXPECT_DOUBLE_EQ(studentTTwoSidedP(0.0, 5.0), 1.0);
    EXPECT_GT(studentTTwoSidedP(40.0, 30.0), 0.0); // far tail keeps its digits
    EXPECT_LT(studentTTwoSidedP(40.0, 30.0), 1e-25);
}

TEST(Welch, WikipediaExampleOne)
{
    const WelchResult r = welchTTest(kA1, kA2);
    EXPECT_NEAR(r.t, -2.45535639828601, 1e-9);
    EXPECT_NEAR(r.df, 24.9885292902314, 1e-9);
    EXPECT_NEAR(r.pValue, 0.021378001462883, 1e-6);
    EXPECT_NEAR(r.pValue, 0.021378001462883, 1e-10);
}

TEST(Welch, WikipediaExampleTwoUnequalSizes)
{
    const WelchResult r = welchTTest(kB1, kB2);
    EXPECT_NEAR(r.t, -1.56543352359851, 1e-9);
    EXPECT_NEAR(r.df, 9.90474124865083, 1e-9);
    EXPECT_NEAR(r.pValue, 0.14884169660533, 1e-6);
    // Symmetric: swapping the samples flips t only.
    const WelchResult swapped = welchTTest(kB2, kB1);
    EXPECT_NEAR(swapped.t, -r.t, 1e-12);
    EXPECT_NEAR(swapped.pValue, r.pValue, 1e-12);
}

TEST(Welch, DegenerateSamples)
{
    const WelchResult same = welchTTest(std::vector<double>{1, 1, 1}, std::vector<double>{1, 1});
    EXPECT_DOUBLE_EQ(same.pValue, 1.0);
    const WelchResult apart = welchTTest(std::vector<double>{1, 1, 1}, std::vector<double>{2, 2});
    EXPECT_DOUBLE_EQ(apart.pValue, 0.0);
    EXPECT_TRUE(std::isinf(apart.t));
    const WelchResult tooSmall = welchTTest(std::vector<double>{1}, std::vector<double>{1, 2});
    EXPECT_TRUE(std::isnan(tooSmall.pValue));
    // Identical samples: t = 0, p = 1 (the baseline against itself).
    EXPECT_DOUBLE_EQ(welchTTest(kA1, kA1).pValue, 1.0);
}

// Repeats of one setting on the progress plot: at each true-evaluation
// count, the quartiles of the runs' best so far, over the runs that got there.
TEST(BestSoFarSpread, QuartilesOverTheRunsThatReachedEachPoint)
{
    const loco::BestCurve a{{20, 1.0}, {40, 2.0}, {60, 3.0}};
    const loco::BestCurve b{{20, 2.0}, {40, 2.0}, {60, 5.0}};
    const loco::BestCurve c{{20, 0.0}, {30, 4.0}}; // in flight: a point between, ends at 30
    const auto spread = loco::bestSoFarSpread({a, b, c});
    ASSERT_EQ(spread.size(), 4u); // x = 20, 30, 40, 60
    EXPECT_EQ(spread[0].x, 20);
    EXPECT_EQ(spread[0].runs, 3);
    EXPECT_DOUBLE_EQ(spread[0].median, 1.0);        // {0, 1, 2}
    EXPECT_DOUBLE_EQ(spread[0].lowerQuartile, 0.5); // type 7: h = 0.5
    EXPECT_DOUBLE_EQ(spread[0].upperQuartile, 1.5);
    EXPECT_EQ(spread[1].x, 30);
    EXPECT_EQ(spread[1].runs, 3);                   // a and b hold their value from 20
    EXPECT_DOUBLE_EQ(spread[1].median, 2.0);        // {1, 2, 4}
    EXPECT_EQ(spread[2].x, 40);
    EXPECT_EQ(spread[2].runs, 2);                   // c has not got this far
    EXPECT_DOUBLE_EQ(spread[2].median, 2.0);
    EXPECT_DOUBLE_EQ(spread[3].median, 4.0);        // {3, 5}
    EXPECT_DOUBLE_EQ(spread[3].lowerQuartile, 3.5);
    EXPECT_DOUBLE_EQ(spread[3].upperQuartile, 4.5);
    EXPECT_TRUE(loco::bestSoFarSpread({}).empty());
    EXPECT_TRUE(loco::bestSoFarSpread({loco::BestCurve{}}).empty());
}
