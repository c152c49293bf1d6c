// SPDX-License-Identifier: GPL-3.0-or-later
// Failure-robust training with the default method (CMA-ES from structured
// starts) on the real simulator: trained on all single failures, a gait
// ends better under that training's own objective than the gait trained on
// the healthy robot with the same number of true evaluations, and it is not
// the start it began from.
#include "optim/optimizationrun.h"
#include "optim/optimizerfactory.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace loco;

namespace {

// The budget of both runs in true evaluations: 56 failure-trained
// generations of twelve candidates under six scenarios (a multiple of 72,
// so both runs spend exactly this much), of the default 10 s gaits.
// Why this budget: a failure-trained generation costs six times a healthy
// one, so at small budgets the healthy run, with six times as many
// generations, is still climbing, and its gait can score better under the
// failures too (seed 1 at 1,008: snake5 2.815 against 2.694, cross 1.175
// against 1.081; cross still at 3,024: 1.189 against 1.179). By 2,016 the
// healthy run has levelled off (cross seed 1: the same best gait from
// 2,016 to 4,032) while the failure-trained one keeps climbing and passes
// it (docs/optimization.md). Before the fix the failure-trained snake5 run
// ended on its start at any of these budgets.
constexpr long long kBudget = 4032;

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

struct Trained
{
    Eigen::VectorXd best;
    double objective = 0;  // of the run's own problem
    Eigen::VectorXd start; // the structured start it searched from
    double startObjective = 0;
    long long evaluations = 0;
};

Trained train(const LocomotionProblem &problem, Evaluator &evaluator)
{
    MethodOptions options;
    options.structuredStarts = kDefaultStructuredStarts;
    OptimizationRun run(problem, std::string(kDefaultMethod), 1, options);
    Trained t;
    run.step(evaluator); // the structured starts: the best of them is where the search begins
    t.start = run.optimizer().stats().best;
    t.startObjective = run.optimizer().stats().bestFitness;
    RunBudget budget;
    budget.evaluations = kBudget;
    EXPECT_TRUE(run.run(evaluator, budget, {}));
    t.best = run.optimizer().stats().best;
    t.objective = run.optimizer().stats().bestFitness;
    t.evaluations = run.trueEvaluations();
    return t;
}

void expectFailureTrainingBeatsHealthyTraining(const char *name)
{
    const Organism organism = robot(name);
    FailureTraining all = *FailureTraining::parse("all:1", organism.moduleCount());
    all.aggregate = FailureTraining::Aggregate::Mean;
    const EvaluationSettings settings; // the default 10 s gaits
    const LocomotionProblem failures(organism, CpgKind::Sine, settings, SimConfig(), all);
    const LocomotionProblem healthy(organism, CpgKind::Sine, settings, SimConfig(), FailureTraining());
    Evaluator evaluator(1);

    const Trained robust = train(failures, evaluator);
    const Trained plain = train(healthy, evaluator);
    const double plainUnderFailures =
        failures.evaluate({plain.best}, stuckCombinations(organism.moduleCount(), 1), evaluator).front();
    std::printf("%s: %lld true evaluations each; mean over the %d scenarios: failure-trained %.4f (its start "
                "%.4f), healthy-trained %.4f\n",
                name, kBudget, organism.moduleCount() + 1, robust.objective, robust.startObjective,
                plainUnderFailures);

    EXPECT_EQ(robust.evaluations, kBudget);
    EXPECT_EQ(plain.evaluations, kBudget);
    EXPECT_GT(robust.objective, plainUnderFailures) << name;
    EXPECT_NE(robust.best, robust.start) << name << ": failure training returned its starting gait";
    EXPECT_GT(robust.objective, robust.startObjective) << name;
}

} // namespace

TEST(FailureTrainingRun, AllSingleFailuresBeatHealthyTrainingOnSnake5)
{
    expectFailureTrainingBeatsHealthyTraining("snake5");
}

TEST(FailureTrainingRun, AllSingleFailuresBeatHealthyTrainingOnTheCross)
{
    expectFailureTrainingBeatsHealthyTraining("cross");
}
