// SPDX-License-Identifier: GPL-3.0-or-later
// Structured starts: the hand-made gaits for any shape, and a CMA-ES that
// starts from the best of them, checkpointed and resumed bit-identically.
#include "../support/resultsupport.h"
#include "cpg/cpg.h"
#include "optim/cmaes.h"
#include "optim/optimizationrun.h"
#include "optim/startedoptimizer.h"
#include "optim/structuredstarts.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace loco;
using loco::testsupport::succeeded;
using loco::testsupport::whyNot;
using loco::testsupport::errorOf;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

Bounds boundsOf(CpgKind kind, int m)
{
    const auto specs = cpgParameterSpecs(kind, m);
    Eigen::VectorXd lower(static_cast<Eigen::Index>(specs.size())), upper(lower.size());
    for (std::size_t i = 0; i < specs.size(); ++i) {
        lower[static_cast<Eigen::Index>(i)] = specs[i].lower;
        upper[static_cast<Eigen::Index>(i)] = specs[i].upper;
    }
    return Bounds{lower, upper};
}

} // namespace

TEST(StructuredStarts, WavesAlongReadingOrderAndAlongTheAxisInsideTheBox)
{
    const Organism quadruped = robot("quadruped");
    for (CpgKind kind : kCpgKinds) {
        const auto starts = structuredStarts(quadruped, kind);
        ASSERT_EQ(starts.size(), 12u);
        const Bounds box = boundsOf(kind, quadruped.moduleCount());
        for (const Eigen::VectorXd &x : starts) {
            ASSERT_EQ(x.size(), box.dimension());
            EXPECT_TRUE((x.array() >= box.lower.array()).all() && (x.array() <= box.upper.array()).all());
            // The nonlinear kinds start uncoupled.
            EXPECT_EQ(x.tail(x.size() - 3 * quadruped.moduleCount()).norm(), 0.0);
        }
    }
    // Sine, c = -2 along the axis: the spine (">>>>", columns 0..3) steps pi/-2 per
    // column; the legs above and below the same spine module are in antiphase.
    const Eigen::VectorXd axis = structuredStarts(quadruped, CpgKind::Sine)[1];
    const auto phase = [&](int id) { return axis[3 * (id - 1) + 2]; };
    const auto spineId = [&](int col) { return *quadruped.moduleAt(3, col); };
    EXPECT_NEAR(std::remainder(phase(spineId(1)) - phase(spineId(0)) + std::numbers::pi / 2, 2 * std::numbers::pi), 0, 1e-12);
    const int upperLeg = *quadruped.moduleAt(2, 0), lowerLeg = *quadruped.moduleAt(4, 0);
    EXPECT_NEAR(std::remainder(phase(upperLeg) - phase(lowerLeg) - std::numbers::pi, 2 * std::numbers::pi), 0, 1e-12);
    EXPECT_NEAR(axis[0], 0.9 * 0.2, 1e-15);
    EXPECT_NEAR(axis[1], 0.9 * std::numbers::pi / 5, 1e-15);
}

TEST(StartedOptimizer, AsksTheStartsThenSearchesFromTheBest)
{
    const Bounds box = boundsOf(CpgKind::Sine, 2);
    std::vector<Eigen::VectorXd> starts(3, Eigen::VectorXd::Constant(6, 0.1));
    starts[1] = Eigen::VectorXd::Constant(6, 0.15);
    starts[2] = Eigen::VectorXd::Constant(6, 0.05);
    Eigen::VectorXd madeAround;
    double toldFitness = 0;
    StartedOptimizer started(box, starts, [&](const Eigen::VectorXd &start, double startFitness) {
        madeAround = start;
        toldFitness = startFitness;
        CmaesSettings settings;
        settings.start = start;
        return std::make_unique<Cmaes>(box, settings, 5);
    });
    EXPECT_EQ(started.method(), "cmaes");
    EXPECT_NE(started.settingsText().find("starts=structured(3)"), std::string::npos) << started.settingsText();
    EXPECT_EQ(started.ask(), starts);
    const std::vector<double> fitness{1.0, 4.0, 2.0};
    started.tell(fitness);
    EXPECT_TRUE(started.started());
    EXPECT_EQ(madeAround, starts[1]);
    EXPECT_EQ(toldFitness, 4.0); // the inner search knows what it has to beat
    OptimizerStats s = started.stats();
    EXPECT_EQ(s.iteration, 1);
    EXPECT_EQ(s.bestFitness, 4.0);
    EXPECT_EQ(s.best, starts[1]);
    EXPECT_NEAR(s.meanFitness, 7.0 / 3, 1e-15);
    // The inner search takes over; a worse generation keeps the start as the best.
    const auto next = started.ask();
    EXPECT_EQ(next.size(), std::size_t(std::make_unique<Cmaes>(box, CmaesSettings{}, 5)->lambda()));
    started.tell(std::vector<double>(next.size(), 0.5));
    s = started.stats();
    EXPECT_EQ(s.iteration, 2);
    EXPECT_EQ(s.bestFitness, 4.0);
    EXPECT_DEATH(StartedOptimizer(box, {}, {}), "broken precondition: .*no start points");
}

TEST(StartedOptimizer, ARunFromStructuredStartsResumesBitIdentically)
{
    EvaluationSettings settings;
    settings.duration = 1.0;
    const LocomotionProblem problem(robot("cross"), CpgKind::Sine, settings, SimConfig(), FailureTraining());
    MethodOptions options;
    options.structuredStarts = true;
    Evaluator evaluator(2);
    OptimizationRun straight(problem, "cmaes", 3, options);
    RunBudget budget;
    budget.iterations = 5;
    ASSERT_TRUE(straight.run(evaluator, budget, {}));
    EXPECT_EQ(straight.history().front().trueEvaluations, 12); // the structured starts
    EXPECT_GE(straight.optimizer().stats().bestFitness, straight.history().front().bestFitness);

    OptimizationRun first(problem, "cmaes", 3, options);
    for (int i = 0; i < 2; ++i)
        first.step(evaluator);
    const QJsonObject saved = first.checkpoint();
    OptimizationRun resumed(problem, "cmaes", 3, options);
    ASSERT_TRUE(succeeded(resumed.restore(saved)));
    ASSERT_TRUE(resumed.run(evaluator, budget, {}));
    EXPECT_EQ(resumed.optimizer().stats().best, straight.optimizer().stats().best);
    EXPECT_EQ(resumed.optimizer().stats().bestFitness, straight.optimizer().stats().bestFitness);
    EXPECT_EQ(resumed.trueEvaluations(), straight.trueEvaluations());

    // A plain CMA-ES cannot continue it.
    OptimizationRun plain(problem, "cmaes", 3, MethodOptions{});
    EXPECT_FALSE(plain.restore(saved));
}

// Under failure training a candidate costs one simulation per scenario, so
// the search finds its step size at the start first (cmaes.h); its state is
// in the checkpoint like the rest, and a healthy run's settings do not change.
TEST(StartedOptimizer, AFailureTrainedRunSearchesItsStepAtTheStartAndResumesBitIdentically)
{
    EvaluationSettings settings;
    settings.duration = 2.0; // the shortest gait where seed 5 has to halve σ (at 1 s a sample reaches the start at once)
    const Organism snake = robot("snake3");
    FailureTraining all = *FailureTraining::parse("all:1", snake.moduleCount());
    const LocomotionProblem problem(snake, CpgKind::Sine, settings, SimConfig(), all);
    MethodOptions options;
    options.structuredStarts = true;
    Evaluator evaluator(2);
    OptimizationRun straight(problem, "cmaes", 5, options);
    EXPECT_EQ(straight.simulationsPerCandidate(), 4u); // healthy + 3 single failures
    EXPECT_NE(straight.settingsText().find("step_search=halve-at-start"), std::string::npos) << straight.settingsText();
    RunBudget budget;
    budget.iterations = 6;
    ASSERT_TRUE(straight.run(evaluator, budget, {}));

    OptimizationRun first(problem, "cmaes", 5, options);
    for (int i = 0; i < 2; ++i)
        first.step(evaluator);
    const QJsonObject saved = first.checkpoint();
    // Saved while σ is still halving at the start.
    const QJsonObject search = saved.value(QStringLiteral("optimizer")).toObject().value(QStringLiteral("inner")).toObject()
                                   .value(QStringLiteral("stepSearch")).toObject();
    EXPECT_TRUE(search.value(QStringLiteral("searching")).toBool());
    EXPECT_EQ(search.value(QStringLiteral("halvings")).toInt(), 1);
    OptimizationRun resumed(problem, "cmaes", 5, options);
    ASSERT_TRUE(succeeded(resumed.restore(saved)));
    ASSERT_TRUE(resumed.run(evaluator, budget, {}));
    EXPECT_EQ(resumed.optimizer().saveState(), straight.optimizer().saveState());
    EXPECT_EQ(resumed.trueEvaluations(), straight.trueEvaluations());

    const LocomotionProblem healthy(snake, CpgKind::Sine, settings, SimConfig(), FailureTraining());
    const OptimizationRun plain(healthy, "cmaes", 5, options);
    EXPECT_EQ(plain.simulationsPerCandidate(), 1u);
    EXPECT_EQ(plain.settingsText().find("step_search"), std::string::npos) << plain.settingsText();
}
