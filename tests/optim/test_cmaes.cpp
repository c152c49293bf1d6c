// SPDX-License-Identifier: GPL-3.0-or-later
#include "../support/resultsupport.h"
#include "cmaesbenchmarks.h"
#include "optim/cmaes.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

#include <cstdio>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace loco {
namespace {

using loco::testsupport::errorOf;
using loco::testsupport::whyNot;
using loco::testsupport::succeeded;

using Objective = std::function<double(const Eigen::VectorXd &)>;

struct RunResult
{
    long long evaluations = 0; // to the target, or the budget
    bool reached = false;
    double best = 0;           // lowest objective seen
    bool allInBox = true;
};

CmaesSettings settings(int lambda, double sigma0 = 0.3, Eigen::VectorXd start = {})
{
    CmaesSettings s;
    s.lambda = lambda;
    s.sigma0 = sigma0;
    s.start = std::move(start);
    return s;
}

bool inBox(const Eigen::VectorXd &x, const Bounds &b)
{
    return (x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all();
}

// Minimizes f (fitness −f) until f <= target or the budget is spent.
RunResult minimize(const Objective &f, const Bounds &bounds, CmaesSettings settings, std::uint64_t seed, double target,
             long long budget)
{
    Cmaes cmaes(bounds, std::move(settings), seed);
    RunResult run;
    run.best = std::numeric_limits<double>::infinity();
    while (run.evaluations < budget && !run.reached) {
        const std::vector<Eigen::VectorXd> points = cmaes.ask();
        std::vector<double> fitness;
        for (const Eigen::VectorXd &x : points) {
            run.allInBox = run.allInBox && inBox(x, bounds);
            const double v = f(x);
            fitness.push_back(-v);
            if (!run.reached)
                ++run.evaluations;
            run.best = std::min(run.best, v);
            run.reached = run.reached || v <= target;
        }
        cmaes.tell(fitness);
    }
    return run;
}

void report(const char *name, const std::vector<RunResult> &runs)
{
    std::printf("%s evaluations:", name);
    for (const RunResult &r : runs)
        std::printf(" %lld%s", r.evaluations, r.reached ? "" : "(miss)");
    std::printf("\n");
}

TEST(Cmaes, DefaultsFollowTheTutorial)
{
    Cmaes cmaes(bench::box(10, -1, 1), {}, 1);
    EXPECT_EQ(cmaes.method(), "cmaes");
    EXPECT_EQ(cmaes.lambda(), 10); // 4 + floor(3 ln 10)
    EXPECT_EQ(cmaes.mu(), 5);
    EXPECT_DOUBLE_EQ(cmaes.sigma(), 0.3);
    const std::string text = cmaes.settingsText();
    EXPECT_NE(text.find("lambda=10"), std::string::npos);
    EXPECT_EQ(text.find('\n'), std::string::npos);
    EXPECT_EQ(Cmaes(bench::box(2, 0, 1), {}, 1).lambda(), 6);

    // Default start: the box centre; the first generation spreads around it.
    Cmaes centred(bench::box(3, 10, 20), settings(200, 0.05), 3);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(3);
    for (const Eigen::VectorXd &x : centred.ask())
        sum += x;
    EXPECT_LT((sum / 200 - Eigen::VectorXd::Constant(3, 15)).norm(), 0.2);
}

TEST(Cmaes, RejectsBadSettings)
{
    EXPECT_DEATH(Cmaes(Bounds{}, {}, 1), "broken precondition: .*dimension >= 1");
    EXPECT_DEATH(Cmaes(bench::box(3, 1, 0), {}, 1), "broken precondition: .*lower <= upper");
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), settings(1), 1), "broken precondition: .*lambda must be");
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), settings(-4), 1), "broken precondition: .*lambda must be");
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), settings(0, 0), 1), "broken precondition: .*sigma0 must be positive");
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), settings(0, 0.3, Eigen::VectorXd::Zero(2)), 1),
                 "broken precondition: .*start point must be finite");
}

TEST(Cmaes, AskIsStableUntilTellAndTellChecksTheCount)
{
    Cmaes cmaes(bench::box(4, -1, 1), {}, 5);
    EXPECT_DEATH(cmaes.tell(std::vector<double>(cmaes.lambda(), 0.0)),
                 "broken precondition: .*without a preceding ask");
    const auto first = cmaes.ask();
    ASSERT_EQ(int(first.size()), cmaes.lambda());
    const auto again = cmaes.ask();
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t k = 0; k < first.size(); ++k)
        EXPECT_EQ(first[k], again[k]);
    EXPECT_DEATH(cmaes.tell(std::vector<double>(first.size() - 1, 0.0)),
                 "broken precondition: .*fitness values, got");
    EXPECT_DEATH(cmaes.tell(std::vector<double>(first.size() + 1, 0.0)),
                 "broken precondition: .*fitness values, got");
    EXPECT_EQ(cmaes.stats().iteration, 0);

    std::vector<double> fitness;
    for (const auto &x : first)
        fitness.push_back(-bench::sphere(x));
    cmaes.tell(fitness);
    const OptimizerStats s = cmaes.stats();
    EXPECT_EQ(s.iteration, 1);
    EXPECT_EQ(s.bestFitness, *std::max_element(fitness.begin(), fitness.end()));
    EXPECT_EQ(s.estimatedEvaluations, 0);
    double mean = 0;
    for (double f : fitness)
        mean += f / double(fitness.size());
    EXPECT_NEAR(s.meanFitness, mean, 1e-12);
    EXPECT_GT(s.stdFitness, 0);
    EXPECT_NE(cmaes.ask()[0], first[0]);
}

TEST(Cmaes, Sphere10D)
{
    // Asymmetric box: the default start (centre 2) is not the optimum.
    std::vector<RunResult> runs;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        runs.push_back(minimize(bench::sphere, bench::box(10, -3, 7), {}, seed, 1e-8, 3000));
        EXPECT_TRUE(runs.back().reached) << "seed " << seed << " best " << runs.back().best;
        EXPECT_TRUE(runs.back().allInBox);
    }
    report("sphere", runs);
}

TEST(Cmaes, RotatedEllipsoid10D)
{
    const bench::RotatedEllipsoid ellipsoid(10);
    std::vector<RunResult> runs;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        runs.push_back(minimize(ellipsoid, bench::box(10, -3, 7), {}, seed, 1e-8, 15000));
        EXPECT_TRUE(runs.back().reached) << "seed " << seed << " best " << runs.back().best;
        EXPECT_TRUE(runs.back().allInBox);
    }
    report("ellipsoid", runs);
}

TEST(Cmaes, Rosenbrock10D)
{
    // A run may end in the local minimum near x1 = -1; most must not.
    std::vector<RunResult> runs;
    int reached = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        runs.push_back(minimize(bench::rosenbrock, bench::box(10, -2, 2), {}, seed, 1e-6, 30000));
        reached += runs.back().reached;
        EXPECT_TRUE(runs.back().allInBox);
    }
    report("rosenbrock", runs);
    EXPECT_GE(reached, 4);
}

TEST(Cmaes, StaysInTheBoxAndFindsABoundaryOptimum)
{
    // Ranges from 0.01 to 100; the optimum lies outside the box in the even
    // coordinates, inside in the odd ones.
    const int n = 6;
    Bounds bounds{Eigen::VectorXd(n), Eigen::VectorXd(n)};
    Eigen::VectorXd target(n), scale(n);
    for (int i = 0; i < n; ++i) {
        scale[i] = std::pow(10.0, i - 2.0);
        bounds.lower[i] = -scale[i];
        bounds.upper[i] = 2 * scale[i];
        target[i] = (i % 2 ? 0.3 : (i % 4 ? -3.0 : 5.0)) * scale[i];
    }
    const auto f = [&](const Eigen::VectorXd &x) { return (x - target).cwiseQuotient(scale).squaredNorm(); };
    Cmaes cmaes(bounds, settings(0, 0.5), 11);
    for (int g = 0; g < 400; ++g) {
        const auto points = cmaes.ask();
        std::vector<double> fitness;
        for (const auto &x : points) {
            ASSERT_TRUE(inBox(x, bounds)) << "generation " << g;
            fitness.push_back(-f(x));
        }
        cmaes.tell(fitness);
    }
    const Eigen::VectorXd optimum = bounds.clamp(target);
    const Eigen::VectorXd best = cmaes.stats().best;
    EXPECT_TRUE(inBox(best, bounds));
    EXPECT_LT((best - optimum).cwiseQuotient(scale).cwiseAbs().maxCoeff(), 1e-6) << best.transpose();
    EXPECT_NEAR(cmaes.stats().bestFitness, -f(optimum), 1e-10);

    // A narrow box with a zero-width parameter stays exactly inside too.
    Bounds flat = bench::box(3, 0, 1);
    flat.lower[1] = flat.upper[1] = 0.25;
    const RunResult r = minimize([](const Eigen::VectorXd &x) { return -x.sum(); }, flat, {}, 2, -1e9, 2000);
    EXPECT_TRUE(r.allInBox);
    EXPECT_NEAR(r.best, -2.25, 1e-9);
}

TEST(Cmaes, NonFiniteFitnessRanksLast)
{
    // Failed evaluations (NaN) must not poison the distribution or the checkpoint.
    Cmaes cmaes(bench::box(4, -3, 7), {}, 8);
    for (int g = 0; g < 150; ++g) {
        std::vector<double> fitness;
        for (const auto &x : cmaes.ask())
            fitness.push_back(x[0] > 1 ? std::numeric_limits<double>::quiet_NaN() : -bench::sphere(x));
        cmaes.tell(fitness);
    }
    EXPECT_TRUE(std::isfinite(cmaes.sigma()));
    EXPECT_GT(cmaes.stats().bestFitness, -1e-8);
    Cmaes copy(bench::box(4, -3, 7), {}, 1);
    EXPECT_TRUE(succeeded(copy.restoreState(QJsonDocument::fromJson(QJsonDocument(cmaes.saveState()).toJson()).object())));
    EXPECT_EQ(copy.ask(), cmaes.ask());
}

std::vector<std::vector<Eigen::VectorXd>> trace(std::uint64_t seed, int generations)
{
    Cmaes cmaes(bench::box(5, -2, 3), {}, seed);
    std::vector<std::vector<Eigen::VectorXd>> asked;
    for (int g = 0; g < generations; ++g) {
        asked.push_back(cmaes.ask());
        std::vector<double> fitness;
        for (const auto &x : asked.back())
            fitness.push_back(-bench::rosenbrock(x));
        cmaes.tell(fitness);
    }
    return asked;
}

TEST(Cmaes, DeterministicBySeed)
{
    const auto a = trace(42, 30), b = trace(42, 30), c = trace(43, 30);
    EXPECT_EQ(a, b);
    EXPECT_NE(a[0], c[0]);
}

void step(Cmaes &cmaes, int generations)
{
    for (int g = 0; g < generations; ++g) {
        std::vector<double> fitness;
        for (const auto &x : cmaes.ask())
            fitness.push_back(-bench::rosenbrock(x));
        cmaes.tell(fitness);
    }
}

Cmaes viaText(const QJsonObject &state, std::uint64_t seed)
{
    const QByteArray text = QJsonDocument(state).toJson(QJsonDocument::Compact);
    Cmaes fresh(bench::box(8, -2, 2), {}, seed);
    EXPECT_TRUE(succeeded(fresh.restoreState(QJsonDocument::fromJson(text).object())));
    return fresh;
}

TEST(Cmaes, CheckpointRoundTrip)
{
    const Bounds bounds = bench::box(8, -2, 2);
    Cmaes whole(bounds, {}, 7);
    step(whole, 20);

    Cmaes first(bounds, {}, 7);
    step(first, 10);
    Cmaes resumed = viaText(first.saveState(), 99);
    step(resumed, 10);

    const OptimizerStats a = whole.stats(), b = resumed.stats();
    EXPECT_EQ(a.iteration, 20);
    EXPECT_EQ(b.iteration, 20);
    EXPECT_EQ(a.bestFitness, b.bestFitness);
    EXPECT_EQ(a.best, b.best);
    EXPECT_EQ(a.meanFitness, b.meanFitness);
    EXPECT_EQ(a.stdFitness, b.stdFitness);
    EXPECT_EQ(whole.sigma(), resumed.sigma());
    EXPECT_EQ(whole.ask(), resumed.ask());

    // Saved between ask() and tell(): the pending generation survives.
    const auto pending = whole.ask();
    Cmaes midway = viaText(whole.saveState(), 5);
    EXPECT_EQ(midway.ask(), pending);
    step(whole, 5);
    step(midway, 5);
    EXPECT_EQ(whole.stats().meanFitness, midway.stats().meanFitness);
    EXPECT_EQ(whole.saveState(), midway.saveState());
}

TEST(Cmaes, RestoreRejectsOtherMethodsAndDimensions)
{
    Cmaes cmaes(bench::box(8, -2, 2), {}, 3);
    step(cmaes, 3);
    const QJsonObject before = cmaes.saveState();
    std::string error;

    QJsonObject other = before;
    other[QStringLiteral("method")] = QStringLiteral("pso");
    error = errorOf(cmaes.restoreState(other)).message;
    EXPECT_NE(error.find("method"), std::string::npos);

    Cmaes small(bench::box(4, -2, 2), {}, 3);
    step(small, 2);
    error.clear();
    error = errorOf(cmaes.restoreState(small.saveState())).message;
    EXPECT_NE(error.find("dimension"), std::string::npos);

    QJsonObject broken = before;
    broken[QStringLiteral("C")] = QStringLiteral("nonsense");
    error.clear();
    error = errorOf(cmaes.restoreState(broken)).message;
    EXPECT_FALSE(error.empty());
    broken = before;
    broken[QStringLiteral("random")] = QStringLiteral("x");
    EXPECT_FALSE(cmaes.restoreState(broken));

    EXPECT_EQ(cmaes.saveState(), before);
    EXPECT_FALSE(cmaes.restoreState(QJsonObject{}));
    EXPECT_EQ(cmaes.saveState(), before);
}

} // namespace
} // namespace loco
