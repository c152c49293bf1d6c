// SPDX-License-Identifier: GPL-3.0-or-later
#include "optim/fitnessestimation.h"

#include <gtest/gtest.h>

#include <vector>

namespace loco {
namespace {

Bounds box(std::initializer_list<double> lower, std::initializer_list<double> upper)
{
    Bounds b;
    b.lower = Eigen::Map<const Eigen::VectorXd>(lower.begin(), Eigen::Index(lower.size()));
    b.upper = Eigen::Map<const Eigen::VectorXd>(upper.begin(), Eigen::Index(upper.size()));
    return b;
}

Eigen::VectorXd vec(double a, double b)
{
    return Eigen::Vector2d(a, b);
}

// Eq. 3.10 with per-dimension ranges (2 and 4 here), worked by hand.
TEST(FitnessEstimation, SimilarityMatchesEq310)
{
    const Bounds b = box({0, -1}, {2, 3});
    // Equal points are fully similar.
    EXPECT_DOUBLE_EQ(similarity(vec(0.5, 1), vec(0.5, 1), b), 1.0);
    // Opposite corners: scaled differences (1, 1) → S = 0.
    EXPECT_DOUBLE_EQ(similarity(b.lower, b.upper, b), 0.0);
    // Differences (−1, 2) scaled by (2, 4) → (−0.5, 0.5), mean square 0.25 → S = 0.5.
    EXPECT_DOUBLE_EQ(similarity(vec(0.5, 1), vec(1.5, -1), b), 0.5);
    // Scaled (0.5, 0): mean square 0.125 → S = 1 − √0.125.
    EXPECT_NEAR(similarity(vec(0, 0), vec(1, 0), b), 0.6464466094067263, 1e-15);
    // Symmetric.
    EXPECT_DOUBLE_EQ(similarity(vec(1, 0), vec(0, 0), b), similarity(vec(0, 0), vec(1, 0), b));
    // The range matters: the same absolute step in the wider dimension is
    // more similar.
    EXPECT_GT(similarity(vec(0, 0), vec(0, 1), b), similarity(vec(0, 0), vec(1, 0), b));
}

// Eqs. 3.13 and 3.14 for four parents in [0,1]², child (0.5, 0.5):
//   p1 (0.5,0.5) S=1          r=1   f=2
//   p2 (0.5,0.7) S=1−√0.02    r=0.5 f=4
//   p3 (0.1,0.5) S=1−√0.08    r=1   f=−1
//   p4 (1,1)     S=0.5        r=0.8 f=10
// w = S·r = 1, 0.4292893219, 0.7171572875, 0.4
// f = Σ w f / Σ w = 2.7489286341765737, r = Σ w² / Σ w = 0.7298813531241194.
TEST(FitnessEstimation, FourParentEstimateMatchesEqs313And314)
{
    const Bounds b = box({0, 0}, {1, 1});
    const Eigen::VectorXd child = vec(0.5, 0.5);
    const Eigen::VectorXd p1 = vec(0.5, 0.5), p2 = vec(0.5, 0.7), p3 = vec(0.1, 0.5), p4 = vec(1, 1);
    EXPECT_NEAR(similarity(child, p2, b), 0.8585786437626906, 1e-15);
    EXPECT_NEAR(similarity(child, p3, b), 0.717157287525381, 1e-15);
    const std::vector<EstimationParent> parents{
        {&p1, {2, 1}}, {&p2, {4, 0.5}}, {&p3, {-1, 1}}, {&p4, {10, 0.8}}};
    const RatedFitness e = estimateFitness(child, parents, b);
    EXPECT_NEAR(e.fitness, 2.7489286341765737, 1e-13);
    EXPECT_NEAR(e.reliability, 0.7298813531241194, 1e-13);
}

TEST(FitnessEstimation, EstimateScalesWithTheFitnessAndReliabilityDoesNot)
{
    // The fitness unit change multiplies every fitness by ten: estimates
    // scale with it, reliabilities (which decide true evaluations) stay.
    const Bounds b = box({0, 0}, {1, 1});
    const Eigen::VectorXd child = vec(0.5, 0.5), p1 = vec(0.4, 0.6), p2 = vec(0.7, 0.2), p3 = vec(0.1, 0.9);
    const std::vector<EstimationParent> metres{{&p1, {0.21, 1}}, {&p2, {-0.05, 0.8}}, {&p3, {0.35, 0.6}}};
    const std::vector<EstimationParent> moduleLengths{{&p1, {2.1, 1}}, {&p2, {-0.5, 0.8}}, {&p3, {3.5, 0.6}}};
    const RatedFitness a = estimateFitness(child, metres, b), c = estimateFitness(child, moduleLengths, b);
    EXPECT_NEAR(c.fitness, 10 * a.fitness, 1e-14);
    EXPECT_EQ(c.reliability, a.reliability);
}

TEST(FitnessEstimation, ChildOnATrueParentAloneIsThatParent)
{
    const Bounds b = box({0, 0}, {1, 1});
    const Eigen::VectorXd p = vec(0.3, 0.9);
    const std::vector<EstimationParent> parents{{&p, {-7.5, 1}}};
    const RatedFitness e = estimateFitness(p, parents, b);
    EXPECT_DOUBLE_EQ(e.fitness, -7.5);
    EXPECT_DOUBLE_EQ(e.reliability, 1.0);
}

TEST(FitnessEstimation, ZeroReliabilityParentHasNoWeight)
{
    const Bounds b = box({0, 0}, {1, 1});
    const Eigen::VectorXd child = vec(0.5, 0.5);
    const Eigen::VectorXd p1 = vec(0.4, 0.5), p2 = vec(0.6, 0.8), useless = vec(0.5, 0.5);
    const std::vector<EstimationParent> two{{&p1, {1, 1}}, {&p2, {3, 0.7}}};
    const std::vector<EstimationParent> three{{&p1, {1, 1}}, {&useless, {1e9, 0}}, {&p2, {3, 0.7}}};
    const RatedFitness a = estimateFitness(child, two, b);
    const RatedFitness c = estimateFitness(child, three, b);
    EXPECT_DOUBLE_EQ(a.fitness, c.fitness);
    EXPECT_DOUBLE_EQ(a.reliability, c.reliability);
    EXPECT_GT(a.fitness, 1.0);
    EXPECT_LT(a.fitness, 3.0);
}

TEST(FitnessEstimation, NoWeightAtAllGivesZeroReliability)
{
    const Bounds b = box({0, 0}, {1, 1});
    const Eigen::VectorXd child = vec(0, 0), corner = vec(1, 1), p = vec(0.2, 0.2);
    // The opposite corner has S = 0; the other parent has r = 0.
    const std::vector<EstimationParent> parents{{&corner, {5, 1}}, {&p, {5, 0}}};
    const RatedFitness e = estimateFitness(child, parents, b);
    EXPECT_EQ(e.reliability, 0.0);
    EXPECT_EQ(e.fitness, 0.0);
    EXPECT_EQ(estimateFitness(child, std::span<const EstimationParent>{}, b).reliability, 0.0);
}

// Σ (S r)² / Σ S r ≤ max S r ≤ 1 for points in the box.
TEST(FitnessEstimation, ReliabilityStaysInUnitIntervalForRandomInputs)
{
    Random random(12345);
    for (int trial = 0; trial < 20000; ++trial) {
        const int n = 1 + random.index(8);
        Bounds b;
        b.lower.resize(n);
        b.upper.resize(n);
        for (int d = 0; d < n; ++d) {
            b.lower[d] = random.uniform(-10, 10);
            b.upper[d] = b.lower[d] + random.uniform(1e-3, 20);
        }
        const auto inside = [&] {
            Eigen::VectorXd x(n);
            for (int d = 0; d < n; ++d)
                x[d] = random.uniform(b.lower[d], b.upper[d]);
            return x;
        };
        const Eigen::VectorXd child = inside();
        const int count = 1 + random.index(6);
        std::vector<Eigen::VectorXd> positions;
        positions.reserve(std::size_t(count));
        std::vector<EstimationParent> parents;
        double lowest = 1e300, highest = -1e300;
        for (int k = 0; k < count; ++k) {
            positions.push_back(inside());
            const double f = random.uniform(-100, 100);
            lowest = std::min(lowest, f);
            highest = std::max(highest, f);
            parents.push_back({&positions.back(), {f, random.uniform()}});
        }
        const double s = similarity(child, positions.front(), b);
        ASSERT_GE(s, 0.0);
        ASSERT_LE(s, 1.0);
        const RatedFitness e = estimateFitness(child, parents, b);
        ASSERT_GE(e.reliability, 0.0) << "trial " << trial;
        ASSERT_LE(e.reliability, 1.0) << "trial " << trial;
        if (e.reliability > 0) {
            // A convex combination stays between the parents' values.
            ASSERT_GE(e.fitness, lowest - 1e-9);
            ASSERT_LE(e.fitness, highest + 1e-9);
        }
    }
}

TEST(FitnessEstimation, TrueEvaluationFloorIsRespected)
{
    Random random(777);
    const RatedFitness reliable{1.0, 0.9};
    const int draws = 100000;
    int trueEvaluations = 0;
    for (int k = 0; k < draws; ++k)
        trueEvaluations += needsTrueEvaluation(reliable, 0.0, 0.6, random) ? 1 : 0;
    const double share = double(trueEvaluations) / draws;
    EXPECT_NEAR(share, 0.6, 0.01);
}

TEST(FitnessEstimation, UnreliableEstimateIsAlwaysEvaluated)
{
    Random random(5);
    const RatedFitness unreliable{3.0, 0.79};
    const RatedFitness reliable{3.0, 0.8};
    int reliableTrue = 0;
    for (int k = 0; k < 10000; ++k) {
        ASSERT_TRUE(needsTrueEvaluation(unreliable, 0.8, 0.0, random));
        ASSERT_TRUE(needsTrueEvaluation(unreliable, 0.8, 0.6, random));
        reliableTrue += needsTrueEvaluation(reliable, 0.8, 0.0, random) ? 1 : 0;
    }
    // At the threshold the estimate is trusted, and with P'_E = 0 nothing
    // forces an evaluation.
    EXPECT_EQ(reliableTrue, 0);
}

TEST(FitnessEstimation, DecisionDrawsExactlyOneNumber)
{
    Random a(99), b(99);
    (void)needsTrueEvaluation({0, 0.1}, 0.8, 0.6, a); // unreliable: still draws
    (void)b.uniform();
    EXPECT_EQ(a.state(), b.state());
    (void)needsTrueEvaluation({0, 1.0}, 0.8, 0.6, a);
    (void)b.uniform();
    EXPECT_EQ(a.state(), b.state());
}

} // namespace
} // namespace loco
