// SPDX-License-Identifier: GPL-3.0-or-later
// The optimization driver on the real simulator: counting, thread
// independence, checkpoints and resume.
#include "../support/resultsupport.h"
#include "optim/batchspreader.h"
#include "optim/bestgait.h"
#include "optim/optimizationrun.h"
#include "organism/gridfile.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

using namespace loco;
using loco::testsupport::succeeded;
using loco::testsupport::whyNot;
using loco::testsupport::errorOf;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

LocomotionProblem quickProblem(const char *name = "snake3", FailureTraining training = {})
{
    EvaluationSettings settings;
    settings.duration = 1.0; // short gaits keep the suite fast
    return LocomotionProblem(robot(name), CpgKind::Sine, settings, SimConfig(), std::move(training));
}

FailureTraining mode(const char *text, int modules)
{
    return *FailureTraining::parse(text, modules);
}

} // namespace

TEST(OptimizationRun, CountsOneTrueEvaluationPerCandidateAndScenario)
{
    Evaluator evaluator(2);
    OptimizationRun healthy(quickProblem(), "pso", 1);
    healthy.step(evaluator);
    EXPECT_EQ(healthy.trueEvaluations(), 20);
    healthy.step(evaluator);
    EXPECT_EQ(healthy.trueEvaluations(), 40);

    OptimizationRun all(quickProblem("snake3", mode("all:1", 3)), "pso", 1);
    all.step(evaluator);
    EXPECT_EQ(all.trueEvaluations(), 20 * 4); // healthy + 3 single failures
    OptimizationRun random(quickProblem("snake3", mode("random:1:2", 3)), "pso", 1);
    random.step(evaluator);
    EXPECT_EQ(random.trueEvaluations(), 20 * 2);
}

// The best gait says what its fitness aggregates over and what it cost, so
// the studio can score it under its own training scenarios.
TEST(OptimizationRun, BestGaitRecordsItsTrainingScenariosAndBudget)
{
    Evaluator evaluator(2);
    OptimizationRun healthy(quickProblem(), "pso", 1);
    healthy.step(evaluator);
    const Gait plain = bestGait(healthy);
    EXPECT_FALSE(plain.training);
    EXPECT_EQ(plain.provenance.trueEvaluations, 20);

    FailureTraining all = mode("all:1", 3);
    all.aggregate = FailureTraining::Aggregate::Mean;
    OptimizationRun trained(quickProblem("snake3", all), "pso", 1);
    trained.step(evaluator);
    const Gait gait = bestGait(trained);
    ASSERT_TRUE(gait.training);
    EXPECT_EQ(gait.training->failures, "all:1");
    EXPECT_EQ(gait.training->aggregate, "mean");
    EXPECT_EQ(gait.training->scenarios, stuckCombinations(3, 1));
    EXPECT_EQ(gait.provenance.trueEvaluations, 80);

    // Random training records the pool it drew from; listed scenarios themselves.
    OptimizationRun random(quickProblem("snake3", mode("random:1:2", 3)), "pso", 1);
    random.step(evaluator);
    EXPECT_EQ(bestGait(random).training->scenarios, stuckCombinations(3, 1));
    FailureTraining listed;
    listed.mode = FailureTraining::Mode::Scenarios;
    listed.scenarios = {FailureScenario(), *FailureScenario::parse("2:limp", 3)};
    listed.scenarioFile = "studio";
    OptimizationRun fromList(quickProblem("snake3", listed), "pso", 1);
    fromList.step(evaluator);
    const Gait listedGait = bestGait(fromList);
    EXPECT_EQ(listedGait.training->scenarios, listed.scenarios);
    EXPECT_EQ(listedGait.training->failures, "scenarios:studio");
}

TEST(OptimizationRun, WorstModePaysForRankingTheScenarios)
{
    Evaluator evaluator(2);
    FailureTraining worst = mode("worst:1:2", 3);
    worst.worstPeriod = 2;
    OptimizationRun run(quickProblem("snake3", worst), "pso", 3);
    run.step(evaluator);
    run.step(evaluator); // re-ranks after this one: the best under all 4 scenarios
    EXPECT_EQ(run.trueEvaluations(), 20 * 2 + 20 * 2 + 4);
}

// Splits every batch into three shares the way MPI ranks do, each share
// computed on its own and put back by job number.
class ThreeShares final : public BatchSpreader
{
public:
    std::vector<double> spread(const LocomotionProblem &problem, const std::vector<Eigen::VectorXd> &candidates,
                               const std::vector<FailureScenario> &scenarios, Evaluator &local) override
    {
        ++batches;
        const std::size_t jobs = candidates.size() * scenarios.size();
        std::vector<double> flat(jobs);
        for (int rank = 0; rank < 3; ++rank) {
            const std::vector<std::size_t> share = shareOfBatch(jobs, rank, 3);
            const std::vector<double> fitness = problem.evaluateJobs(candidates, scenarios, share, local);
            for (std::size_t k = 0; k < share.size(); ++k)
                flat[share[k]] = fitness[k];
        }
        return flat;
    }
    int batches = 0;
};

TEST(OptimizationRun, BatchesSplitIntoSharesGiveTheSameResult)
{
    EXPECT_EQ(shareOfBatch(7, 1, 3), (std::vector<std::size_t>{1, 4}));
    EXPECT_TRUE(shareOfBatch(2, 2, 3).empty());
    const auto bestAfter = [](BatchSpreader *spreader) {
        Evaluator evaluator(2);
        evaluator.setSpreader(spreader);
        OptimizationRun run(quickProblem("snake3", mode("worst:1:2", 3)), "pso", 5);
        run.run(evaluator, RunBudget{11, 0}, {}); // iteration 10 re-ranks the scenarios: a batch of its own
        return std::pair{run.optimizer().stats().best, run.trueEvaluations()};
    };
    ThreeShares shares;
    const auto whole = bestAfter(nullptr), split = bestAfter(&shares);
    EXPECT_EQ(shares.batches, 12);
    EXPECT_EQ(whole.first, split.first);
    EXPECT_EQ(whole.second, split.second);
}

TEST(OptimizationRun, SameResultOnOneAndTwoThreads)
{
    auto bestAfter = [](int threads) {
        Evaluator evaluator(threads);
        OptimizationRun run(quickProblem("snake4"), "pso", 7);
        run.run(evaluator, RunBudget{3, 0}, {});
        return std::pair{run.optimizer().stats().best, run.optimizer().stats().bestFitness};
    };
    const auto one = bestAfter(1), two = bestAfter(2);
    EXPECT_EQ(one.first, two.first);
    EXPECT_EQ(one.second, two.second);
}

// The opt-in QuickStep path on the most contact-rich robot: each world
// draws its own constraint shuffles, so the thread count cannot change them.
TEST(OptimizationRun, QuickStepGivesTheSameQuadrupedResultOnOneAndTwoThreads)
{
    auto bestAfter = [](int threads) {
        Evaluator evaluator(threads);
        EvaluationSettings settings;
        settings.duration = 1.0;
        OptimizationRun run(LocomotionProblem(robot("quadruped"), CpgKind::Sine, settings, fastSimConfig(), FailureTraining{}), "cmaes", 3);
        run.run(evaluator, RunBudget{3, 0}, {});
        return std::pair{run.optimizer().stats().best, run.optimizer().stats().bestFitness};
    };
    const auto one = bestAfter(1), two = bestAfter(2);
    EXPECT_EQ(one.first, two.first);
    EXPECT_EQ(one.second, two.second);
}

TEST(OptimizationRun, ResumedRunEndsIdenticalToAnUninterruptedOne)
{
    for (const char *method : {"pso", "fe-pso", "ga", "cmaes"}) {
        Evaluator evaluator(2);
        OptimizationRun straight(quickProblem("snake3", mode("random:1:2", 3)), method, 11);
        straight.run(evaluator, RunBudget{4, 0}, {});

        OptimizationRun first(quickProblem("snake3", mode("random:1:2", 3)), method, 11);
        first.run(evaluator, RunBudget{2, 0}, {});
        const QByteArray saved = QJsonDocument(first.checkpoint()).toJson();
        OptimizationRun resumed(quickProblem("snake3", mode("random:1:2", 3)), method, 11);
        ASSERT_TRUE(succeeded(resumed.restore(QJsonDocument::fromJson(saved).object()))) << method;
        resumed.run(evaluator, RunBudget{4, 0}, {});

        EXPECT_EQ(resumed.optimizer().stats().best, straight.optimizer().stats().best) << method;
        EXPECT_EQ(resumed.optimizer().stats().bestFitness, straight.optimizer().stats().bestFitness) << method;
        EXPECT_EQ(resumed.trueEvaluations(), straight.trueEvaluations()) << method;
        ASSERT_EQ(resumed.history().size(), straight.history().size());
        for (std::size_t i = 0; i < straight.history().size(); ++i)
            EXPECT_EQ(resumed.history()[i].meanFitness, straight.history()[i].meanFitness) << method << " " << i;
    }
}

TEST(OptimizationRun, RefusesACheckpointOfAnotherProblem)
{
    Evaluator evaluator(1);
    OptimizationRun run(quickProblem("snake3"), "pso", 1);
    run.step(evaluator);
    const QJsonObject saved = run.checkpoint();

    OptimizationRun other(quickProblem("snake4"), "pso", 1);
    std::string error = errorOf(other.restore(saved)).message;
    EXPECT_NE(error.find("another problem: its organism_hash"), std::string::npos) << error;
    EXPECT_EQ(other.iteration(), 0);

    OptimizationRun otherSeed(quickProblem("snake3"), "pso", 2);
    error = errorOf(otherSeed.restore(saved)).message;
    EXPECT_NE(error.find("seed 1"), std::string::npos) << error;

    QJsonObject corrupt = saved;
    corrupt.insert(QStringLiteral("random"), QStringLiteral("garbage"));
    OptimizationRun same(quickProblem("snake3"), "pso", 1);
    error = errorOf(same.restore(corrupt)).message;
    EXPECT_EQ(error.rfind("corrupt checkpoint", 0), 0u) << error;
    error = errorOf(same.restore(QJsonObject{{QStringLiteral("format"), QStringLiteral("x")}})).message;
    EXPECT_EQ(error, "not a LocoStudio checkpoint");

    // A checkpoint written before fitness counted module lengths is refused
    // with the reason, not continued on a mixed scale.
    QJsonObject metres = saved;
    metres.insert(QStringLiteral("version"), 1);
    error = errorOf(same.restore(metres)).message;
    EXPECT_NE(error.find("format 1 checkpoint"), std::string::npos) << error;
    EXPECT_NE(error.find("metres"), std::string::npos) << error;
    EXPECT_EQ(same.iteration(), 0);
}

TEST(OptimizationRun, ProgressCallbackCanStopTheRun)
{
    Evaluator evaluator(2);
    OptimizationRun run(quickProblem(), "pso", 1);
    int calls = 0;
    const bool finished = run.run(evaluator, RunBudget{10, 0}, [&](const ProgressRecord &r) {
        EXPECT_EQ(r.iteration, calls + 1);
        EXPECT_GE(r.bestFitness, r.meanFitness - 1e-12);
        return ++calls < 2;
    });
    EXPECT_FALSE(finished);
    EXPECT_EQ(run.iteration(), 2);
}

TEST(OptimizationRun, EvaluationBudgetStopsAfterTheCrossingIteration)
{
    Evaluator evaluator(2);
    OptimizationRun run(quickProblem(), "pso", 1);
    EXPECT_TRUE(run.run(evaluator, RunBudget{0, 50}, {}));
    EXPECT_EQ(run.trueEvaluations(), 60);
}
