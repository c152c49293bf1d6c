// SPDX-License-Identifier: GPL-3.0-or-later
// Training across physics ranges: the ranges file and its located errors,
// the seeded draws, and runs that evaluate every candidate under each drawn
// physics — the same on any thread count or batch split, and different from
// a run on the base physics alone.
#include "../support/resultsupport.h"
#include "gait/gait.h"
#include "optim/batchspreader.h"
#include "optim/bestgait.h"
#include "optim/optimizationrequest.h"
#include "optim/optimizationrun.h"
#include "optim/rangespread.h"
#include "organism/gridfile.h"
#include "sim/physicsranges.h"

#include <QJsonArray>
#include <QFile>
#include <QJsonDocument>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace loco;
using loco::testsupport::errorOf;
using loco::testsupport::succeeded;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

Result<PhysicsRanges> parse(const char *text)
{
    return PhysicsRanges::parse(QByteArray(text), "r.json");
}

// The ranges of the measurement in docs/optimization.md.
PhysicsRanges sample()
{
    auto r = parse(R"({"friction": [0.5, 1.2], "gain": [3, 6], "module_mass": [0.9, 1.3], "samples": 4})");
    EXPECT_TRUE(succeeded(r));
    return *r;
}

OptimizationRequest quickRequest(std::optional<PhysicsRanges> ranges, int threads = 1)
{
    OptimizationRequest r;
    r.method = "pso";
    r.seconds = 1.0;
    r.iterations = 2;
    r.coefficients.population = 6;
    r.seed = 5;
    r.threads = threads;
    r.simRanges = std::move(ranges);
    return r;
}

struct Outcome
{
    Eigen::VectorXd best;
    double fitness = 0;
    long long evaluations = 0;
    QJsonObject checkpoint;
};

Outcome runOf(const OptimizationRequest &request, const char *robotName = "snake3", BatchSpreader *spreader = nullptr)
{
    auto problem = request.problem(robot(robotName));
    EXPECT_TRUE(succeeded(problem));
    Evaluator evaluator(request.threads);
    evaluator.setSpreader(spreader);
    OptimizationRun run(*problem, request.method, request.seed, request.methodOptions());
    run.run(evaluator, request.budget(), {});
    return {run.optimizer().stats().best, run.optimizer().stats().bestFitness, run.trueEvaluations(), run.checkpoint()};
}

// Splits every batch into three shares by job number the way the MPI
// spreader does (app/cli/mpibatchspreader.cpp), physics index included.
class ThreeShares final : public BatchSpreader
{
public:
    std::vector<double> spread(const LocomotionProblem &problem, const std::vector<Eigen::VectorXd> &candidates,
                               const std::vector<FailureScenario> &scenarios, Evaluator &local) override
    {
        const std::size_t jobs = candidates.size() * scenarios.size() * problem.physicsCount();
        std::vector<double> flat(jobs);
        for (int rank = 0; rank < 3; ++rank) {
            const std::vector<std::size_t> share = shareOfBatch(jobs, rank, 3);
            const std::vector<double> fitness = problem.evaluateJobs(candidates, scenarios, share, local);
            for (std::size_t k = 0; k < share.size(); ++k)
                flat[share[k]] = fitness[k];
        }
        return flat;
    }
};

} // namespace

TEST(PhysicsRanges, ReadsAFileInFieldOrder)
{
    auto r = parse(R"({"module_mass": [0.9, 1.3], "friction": [0.5, 1.2], "samples": 3, "aggregate": "worst",
                       "distribution": "log-uniform", "description": "x"})");
    ASSERT_TRUE(succeeded(r));
    ASSERT_EQ(r->ranges.size(), 2u);
    EXPECT_EQ(r->ranges[0], (PhysicsRange{"friction", 0.5, 1.2})); // simConfigFields() order, not the file's
    EXPECT_EQ(r->ranges[1], (PhysicsRange{"module_mass", 0.9, 1.3}));
    EXPECT_EQ(r->samples, 3);
    EXPECT_EQ(r->aggregate, PhysicsRanges::Aggregate::Worst);
    EXPECT_EQ(r->distribution, PhysicsRanges::Distribution::LogUniform);
    auto again = PhysicsRanges::fromJson(r->toJson());
    ASSERT_TRUE(succeeded(again));
    EXPECT_EQ(*again, *r);
}

TEST(PhysicsRanges, LocatesEveryBadEntry)
{
    struct Case
    {
        const char *text;
        int line, column;
        const char *says;
    };
    const Case cases[] = {
        {"{\n  \"friction\": [0.5, 1.2],\n  \"frction\": [1, 2]\n}", 3, 3, "unknown key \"frction\""},
        {"{\n  \"friction\": [1.2, 0.5]\n}", 2, 3, "reversed"},
        {"{\n  \"friction\": [0.5, 20]\n}", 2, 3, "leaves the field's range [0, 10]"},
        {"{\n  \"gain\": [0, 5]\n}", 2, 3, "leaves the field's range (0, 1000]"},
        {"{\n  \"contacts_per_pair\": [1.5, 4]\n}", 2, 3, "whole numbers"},
        {"{\n  \"friction\": [0.5],\n  \"samples\": 2\n}", 2, 3, "interval [low, high] of two numbers"},
        {"{\n  \"friction\": [0.5, 1],\n  \"samples\": 0\n}", 3, 3, "samples must be a whole number 1..64"},
        {"{\n  \"friction\": [0.5, 1],\n  \"samples\": 2.5\n}", 3, 3, "samples must be a whole number"},
        {"{\n  \"friction\": [0.5, 1],\n  \"aggregate\": \"sum\"\n}", 3, 3, "aggregate must be \"mean\" or \"worst\""},
        {"{\n  \"friction\": [0, 1],\n  \"distribution\": \"log-uniform\"\n}", 3, 3, "log-uniform needs positive"},
        {"{\n  \"friction\": [0.5, 1],\n  \"friction\": [0.6, 1]\n}", 3, 3, "given twice"},
        {"{\n  \"samples\": 2\n}", 1, 1, "no field has a range"},
        {"{\n  \"friction\": [0.5, 1],\n}", 3, 0, "malformed JSON"}, // the column is the JSON parser's
    };
    for (const Case &c : cases) {
        const Error e = errorOf(parse(c.text));
        EXPECT_EQ(e.file, "r.json") << c.text;
        EXPECT_EQ(e.line, c.line) << c.text << ": " << e.toString();
        if (c.column > 0) {
            EXPECT_EQ(e.column, c.column) << c.text << ": " << e.toString();
        }
        EXPECT_NE(e.message.find(c.says), std::string::npos) << e.toString();
    }
}

TEST(PhysicsRanges, DrawsAreSeededInsideTheirIntervalsAndChangeWithTheSeed)
{
    const PhysicsRanges r = sample();
    SimConfig base;
    base.torqueLimit = 12;
    const std::vector<SimConfig> one = r.draw(base, 1), again = r.draw(base, 1), other = r.draw(base, 2);
    ASSERT_EQ(one.size(), 4u);
    EXPECT_EQ(one, again);
    EXPECT_NE(one, other);
    for (const SimConfig &c : one) {
        EXPECT_GE(c.friction, 0.5);
        EXPECT_LE(c.friction, 1.2);
        EXPECT_GE(c.gain, 3);
        EXPECT_LE(c.gain, 6);
        EXPECT_GE(c.moduleMass, 0.9);
        EXPECT_LE(c.moduleMass, 1.3);
        EXPECT_EQ(c.torqueLimit, 12); // unranged fields keep the base's value
    }
    EXPECT_NE(one[0].friction, one[1].friction); // k different physics, not one drawn k times
}

TEST(PhysicsRanges, LogUniformAndWholeNumberDrawsStayInside)
{
    auto r = parse(R"({"cfm": [1e-6, 1e-3], "contacts_per_pair": [2, 3], "samples": 64,
                       "distribution": "log-uniform"})");
    ASSERT_TRUE(succeeded(r));
    int below = 0;
    std::set<int> contacts;
    for (const SimConfig &c : r->draw(SimConfig(), 9)) {
        EXPECT_GE(c.cfm, 1e-6);
        EXPECT_LE(c.cfm, 1e-3);
        below += c.cfm < std::sqrt(1e-6 * 1e-3) ? 1 : 0;
        contacts.insert(c.contactsPerPair);
    }
    // Log-uniform: about half the draws below the geometric middle (uniform
    // would put ~3 % there).
    EXPECT_GT(below, 16);
    EXPECT_LT(below, 48);
    EXPECT_EQ(contacts, (std::set<int>{2, 3}));
}

TEST(PhysicsRanges, WorstIsAtMostTheMeanOverTheSameDrawnPhysics)
{
    PhysicsRanges mean = sample(), worst = sample();
    worst.aggregate = PhysicsRanges::Aggregate::Worst;
    auto meanProblem = quickRequest(mean).problem(robot("snake3"));
    auto worstProblem = quickRequest(worst).problem(robot("snake3"));
    ASSERT_TRUE(succeeded(meanProblem));
    ASSERT_TRUE(succeeded(worstProblem));
    ASSERT_EQ(meanProblem->drawnPhysics(), worstProblem->drawnPhysics());
    Evaluator evaluator(2);
    const Bounds &b = meanProblem->bounds();
    std::vector<Eigen::VectorXd> candidates;
    for (double t : {0.2, 0.5, 0.8})
        candidates.push_back(b.lower + t * (b.upper - b.lower));
    const std::vector<FailureScenario> healthy{FailureScenario()};
    const std::vector<double> m = meanProblem->evaluate(candidates, healthy, evaluator);
    const std::vector<double> w = worstProblem->evaluate(candidates, healthy, evaluator);
    bool someStrictlyBelow = false;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        EXPECT_LE(w[c], m[c]);
        someStrictlyBelow = someStrictlyBelow || w[c] < m[c];
        // The mean is the mean of the k single simulations under the drawn physics.
        const RangeSpread spread = measureRangeSpread(meanProblem->organism(), meanProblem->kind(),
                                                      std::span<const double>(candidates[c].data(), candidates[c].size()),
                                                      meanProblem->settings(), meanProblem->drawnPhysics(),
                                                      FailureScenario(), evaluator);
        EXPECT_DOUBLE_EQ(spread.meanFitness, m[c]);
        EXPECT_EQ(spread.worstFitness, w[c]);
        EXPECT_LE(spread.worstDx, spread.meanDx);
        EXPECT_LE(spread.meanDx, spread.bestDx);
    }
    EXPECT_TRUE(someStrictlyBelow); // the physics do differ
}

TEST(PhysicsRanges, RunIsTheSameOnOneAndTwoThreadsAndSplitBatches)
{
    const Outcome one = runOf(quickRequest(sample(), 1));
    const Outcome two = runOf(quickRequest(sample(), 2));
    ThreeShares shares;
    const Outcome split = runOf(quickRequest(sample(), 2), "snake3", &shares);
    EXPECT_EQ(one.best, two.best);
    EXPECT_EQ(one.fitness, two.fitness);
    EXPECT_EQ(one.best, split.best);
    EXPECT_EQ(one.fitness, split.fitness);
    // Each of the 2 iterations runs 6 candidates under 4 physics.
    EXPECT_EQ(one.evaluations, 2 * 6 * 4);
}

TEST(PhysicsRanges, RunDiffersFromOneWithoutRangesAndWithAnotherSeed)
{
    const Outcome plain = runOf(quickRequest(std::nullopt));
    const Outcome ranged = runOf(quickRequest(sample()));
    EXPECT_NE(plain.fitness, ranged.fitness);
    EXPECT_EQ(plain.evaluations, 2 * 6);
    OptimizationRequest reseeded = quickRequest(sample());
    reseeded.seed = 6;
    auto a = quickRequest(sample()).problem(robot("snake3"));
    auto b = reseeded.problem(robot("snake3"));
    ASSERT_TRUE(succeeded(a));
    ASSERT_TRUE(succeeded(b));
    EXPECT_NE(a->drawnPhysics(), b->drawnPhysics());
}

TEST(PhysicsRanges, AddingRangesLeavesFailureSamplingAlone)
{
    OptimizationRequest plain = quickRequest(std::nullopt), ranged = quickRequest(sample());
    plain.failures = ranged.failures = "random:1:2";
    const Outcome a = runOf(plain), b = runOf(ranged);
    // The scenario stream's state after the same iterations: the same draws.
    EXPECT_EQ(a.checkpoint.value(QStringLiteral("random")), b.checkpoint.value(QStringLiteral("random")));
    EXPECT_EQ(b.evaluations, 2 * 6 * 2 * 4);
}

TEST(PhysicsRanges, WithoutRangesNothingIsRecorded)
{
    const OptimizationRequest plain = quickRequest(std::nullopt);
    EXPECT_FALSE(plain.toJson().contains(QStringLiteral("sim_ranges")));
    auto problem = plain.problem(robot("snake3"));
    ASSERT_TRUE(succeeded(problem));
    EXPECT_FALSE(OptimizationRun::problemIdentity(*problem).contains(QStringLiteral("sim_ranges")));
    EXPECT_EQ(problem->physicsCount(), 1u);
    OptimizationRun run(*problem, "pso", 5);
    EXPECT_EQ(gaitToJson(bestGait(run)).find("sim_ranges"), std::string::npos);
}

TEST(PhysicsRanges, RequestGaitAndCheckpointCarryTheRanges)
{
    const OptimizationRequest asked = quickRequest(sample());
    auto back = OptimizationRequest::fromJson(asked.toJson());
    ASSERT_TRUE(succeeded(back));
    EXPECT_EQ(*back, asked);

    QJsonObject bad = asked.toJson();
    bad.insert(QStringLiteral("sim_ranges"), QJsonObject{{QStringLiteral("friction"), QJsonArray{2, 1}}});
    const RequestError e = errorOf(OptimizationRequest::fromJson(bad));
    EXPECT_EQ(e.key, "sim_ranges");
    EXPECT_TRUE(e.message.contains(QStringLiteral("reversed"))) << e.message.toStdString();

    auto problem = asked.problem(robot("snake3"));
    ASSERT_TRUE(succeeded(problem));
    Evaluator evaluator(2);
    OptimizationRun run(*problem, "pso", asked.seed);
    run.step(evaluator);
    const Gait gait = bestGait(run);
    ASSERT_TRUE(gait.simRanges);
    auto read = gaitFromJson(gaitToJson(gait), "g.json");
    ASSERT_TRUE(succeeded(read));
    EXPECT_EQ(read->simRanges, gait.simRanges);
    EXPECT_EQ(read->drawnPhysics, problem->drawnPhysics());

    // A checkpoint continues with the same ranges, so with the same draws.
    auto continued = OptimizationRequest::fromCheckpoint(run.checkpoint(), quickRequest(std::nullopt));
    ASSERT_TRUE(succeeded(continued));
    EXPECT_EQ(continued->simRanges, asked.simRanges);
    auto plainProblem = quickRequest(std::nullopt).problem(robot("snake3"));
    OptimizationRun plainRun(*plainProblem, "pso", asked.seed);
    EXPECT_FALSE(plainRun.restore(run.checkpoint())); // another problem: it trained across physics
}

// The schema in docs/ lists exactly the keys a ranges file has, each
// field's interval bounded by the field's range.
TEST(PhysicsRanges, TheSchemaListsEveryKeyAndRange)
{
    QFile file(QStringLiteral(LOCO_SOURCE_DIR "/docs/physics-ranges.schema.json"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject properties =
        QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("properties")).toObject();
    QStringList expected{QStringLiteral("$schema"), QStringLiteral("description"), QStringLiteral("samples"),
                         QStringLiteral("distribution"), QStringLiteral("aggregate")};
    for (const SimConfigField &f : simConfigFields()) {
        expected.append(QLatin1String(f.name));
        const QJsonObject item = properties.value(QLatin1String(f.name)).toObject().value(QStringLiteral("items")).toObject();
        EXPECT_EQ(item.value(QStringLiteral("maximum")).toDouble(), f.upper) << f.name;
        EXPECT_EQ(item.value(f.lowerOpen ? QStringLiteral("exclusiveMinimum") : QStringLiteral("minimum")).toDouble(), f.lower)
            << f.name;
        EXPECT_EQ(item.value(QStringLiteral("type")).toString(),
                  f.intMember ? QStringLiteral("integer") : QStringLiteral("number"))
            << f.name;
    }
    QStringList listed = properties.keys();
    listed.sort();
    expected.sort();
    EXPECT_EQ(listed, expected);
}
