// SPDX-License-Identifier: GPL-3.0-or-later
// CMA-ES from a start of known fitness: it finds its step size at the
// start (σ halves while no sample reaches the start) before the usual
// update, and a start that a sample reaches at once changes nothing.
#include "../support/resultsupport.h"
#include "cmaesbenchmarks.h"
#include "optim/cmaes.h"

#include <QJsonDocument>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace loco {
namespace {

// A narrow peak at `peak`, where every sample of σ = 0.2 around it is far
// worse: the shape of a structured start on snake5 (docs/optimization.md).
double narrowPeak(const Eigen::VectorXd &x, const Eigen::VectorXd &peak)
{
    return -1000 * (x - peak).squaredNorm();
}

CmaesSettings fromStart(const Eigen::VectorXd &start, std::optional<double> startFitness)
{
    CmaesSettings s;
    s.sigma0 = 0.2;
    s.start = start;
    s.startFitness = startFitness;
    return s;
}

std::vector<double> tellPeak(Cmaes &cmaes, const Eigen::VectorXd &peak)
{
    std::vector<double> fitness;
    for (const Eigen::VectorXd &x : cmaes.ask())
        fitness.push_back(narrowPeak(x, peak));
    cmaes.tell(fitness);
    return fitness;
}

// Each generation's samples, centred: their mean tells where the search is.
Eigen::VectorXd centreOf(const std::vector<Eigen::VectorXd> &points)
{
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(points.front().size());
    for (const Eigen::VectorXd &p : points)
        sum += p;
    return sum / double(points.size());
}

TEST(CmaesStepSearch, HalvesSigmaAtTheStartUntilASampleReachesIt)
{
    const Bounds box = bench::box(6, 0, 1);
    const Eigen::VectorXd peak = Eigen::VectorXd::Constant(6, 0.4);
    // The start is a little off the peak: close enough that small steps
    // improve on it, far enough that σ0 = 0.2 steps never do.
    const Eigen::VectorXd start = peak + Eigen::VectorXd::Constant(6, 0.01);
    const double startFitness = narrowPeak(start, peak);
    Cmaes cmaes(box, fromStart(start, startFitness), 3);
    EXPECT_NE(cmaes.settingsText().find("step_search=halve-at-start"), std::string::npos) << cmaes.settingsText();

    double sigma = 0.2;
    int halvings = 0;
    for (;;) {
        const std::vector<Eigen::VectorXd> points = cmaes.ask();
        // Until a sample reaches the start, the search stays centred on it.
        EXPECT_LT((centreOf(points) - start).norm(), 3 * sigma) << "generation " << halvings;
        const std::vector<double> fitness = tellPeak(cmaes, peak);
        if (*std::max_element(fitness.begin(), fitness.end()) >= startFitness)
            break;
        sigma /= 2;
        ++halvings;
        ASSERT_EQ(cmaes.sigma(), sigma) << "generation " << halvings;
        ASSERT_LT(halvings, kMaxStartHalvings);
    }
    EXPECT_GE(halvings, 2); // σ0 = 0.2 is far too wide for this start
    EXPECT_EQ(cmaes.stats().iteration, halvings + 1); // every generation counts
    // From here the usual update runs: σ follows the evolution path, not halvings.
    EXPECT_NE(cmaes.sigma(), sigma / 2);
    EXPECT_GE(cmaes.stats().bestFitness, startFitness);
}

TEST(CmaesStepSearch, StopsHalvingAfterTheLimit)
{
    const Bounds box = bench::box(4, 0, 1);
    const Eigen::VectorXd peak = Eigen::VectorXd::Constant(4, 0.5);
    // Told a fitness no sample can reach (the peak's own, at the peak).
    Cmaes cmaes(box, fromStart(peak, 0.0), 9);
    for (int g = 0; g < kMaxStartHalvings; ++g)
        tellPeak(cmaes, peak);
    EXPECT_DOUBLE_EQ(cmaes.sigma(), 0.2 / 64);
    tellPeak(cmaes, peak); // the usual update now
    EXPECT_NE(cmaes.sigma(), 0.2 / 128);
}

TEST(CmaesStepSearch, AStartThatASampleReachesAtOnceChangesNothing)
{
    const Bounds box = bench::box(8, -2, 2);
    const Eigen::VectorXd start = Eigen::VectorXd::Constant(8, 1.9); // a poor start
    const auto fitness = [](const Eigen::VectorXd &x) { return -bench::rosenbrock(x); };
    CmaesSettings told = fromStart(start, fitness(start));
    CmaesSettings plain = told;
    plain.startFitness.reset();
    Cmaes a(box, told, 4), b(box, plain, 4);
    for (int g = 0; g < 15; ++g) {
        const auto points = a.ask();
        ASSERT_EQ(points, b.ask()) << "generation " << g;
        std::vector<double> f;
        for (const auto &x : points)
            f.push_back(fitness(x));
        if (g == 0) { // what this test is about: the first generation already reaches the start
            ASSERT_GE(*std::max_element(f.begin(), f.end()), fitness(start));
        }
        a.tell(f);
        b.tell(f);
    }
    EXPECT_EQ(a.sigma(), b.sigma());
    EXPECT_EQ(a.stats().best, b.stats().best);
}

TEST(CmaesStepSearch, ResumesMidSearchBitIdentically)
{
    const Bounds box = bench::box(6, 0, 1);
    const Eigen::VectorXd peak = Eigen::VectorXd::Constant(6, 0.4);
    const Eigen::VectorXd start = peak + Eigen::VectorXd::Constant(6, 0.003);
    const CmaesSettings settings = fromStart(start, narrowPeak(start, peak));
    Cmaes whole(box, settings, 11), first(box, settings, 11);
    for (int g = 0; g < 12; ++g)
        tellPeak(whole, peak);
    for (int g = 0; g < 2; ++g)
        tellPeak(first, peak);
    ASSERT_EQ(first.sigma(), 0.05); // still searching its step size

    const QByteArray text = QJsonDocument(first.saveState()).toJson(QJsonDocument::Compact);
    Cmaes resumed(box, settings, 99);
    ASSERT_TRUE(testsupport::succeeded(resumed.restoreState(QJsonDocument::fromJson(text).object())));
    for (int g = 0; g < 10; ++g)
        tellPeak(resumed, peak);
    EXPECT_EQ(resumed.saveState(), whole.saveState());

    // A checkpoint without the step search (an older version's) is refused
    // by a search that does one, and the other way round.
    QJsonObject old = first.saveState();
    old.remove(QStringLiteral("stepSearch"));
    const std::string refused = testsupport::whyNot(resumed.restoreState(old));
    EXPECT_NE(refused.find("step search"), std::string::npos) << refused;
    CmaesSettings plain = settings;
    plain.startFitness.reset();
    Cmaes usual(box, plain, 11);
    EXPECT_FALSE(usual.restoreState(first.saveState()));
    EXPECT_EQ(resumed.saveState(), whole.saveState()); // unchanged by the refusals
}

TEST(CmaesStepSearch, NeedsAStartAndAFiniteFitness)
{
    CmaesSettings noStart;
    noStart.startFitness = 1.0;
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), noStart, 1), "broken precondition: .*start fitness needs a start point");
    EXPECT_DEATH(Cmaes(bench::box(3, 0, 1), fromStart(Eigen::VectorXd::Zero(3), std::nan("")), 1),
                 "broken precondition: .*must be finite");
}

} // namespace
} // namespace loco
