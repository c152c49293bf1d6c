// Structured starts: the hand-made gaits for any shape, and a CMA-ES that
// starts from the best of them, checkpointed and resumed bit-identically.
#include "cpg/cpg.h"
#include "optim/cmaes.h"
#include "optim/optimizationrun.h"
#include "optim/startedoptimizer.h"
#include "optim/mirrorsharing.h"
#include "optim/structuredstarts.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace loco;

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
    StartedOptimizer started(box, starts, [&](const Eigen::VectorXd &start) {
        madeAround = start;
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
    EXPECT_THROW(StartedOptimizer(box, {}, {}), std::invalid_argument);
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
    std::string error;
    ASSERT_TRUE(resumed.restore(saved, error)) << error;
    ASSERT_TRUE(resumed.run(evaluator, budget, {}));
    EXPECT_EQ(resumed.optimizer().stats().best, straight.optimizer().stats().best);
    EXPECT_EQ(resumed.optimizer().stats().bestFitness, straight.optimizer().stats().bestFitness);
    EXPECT_EQ(resumed.trueEvaluations(), straight.trueEvaluations());

    // A plain CMA-ES cannot continue it.
    OptimizationRun plain(problem, "cmaes", 3, MethodOptions{});
    EXPECT_FALSE(plain.restore(saved, error));
}

TEST(MirrorSharing, MirroredModulesShareFrequencyAndAmplitude)
{
    const auto quadruped = MirrorSharing::forOrganism(robot("quadruped"));
    ASSERT_TRUE(quadruped);
    EXPECT_EQ(quadruped->fullSize(), 48);
    EXPECT_EQ(quadruped->pairCount(), 6);
    EXPECT_EQ(quadruped->reducedSize(), 31);
    const auto lizard = MirrorSharing::forOrganism(robot("lizard"));
    ASSERT_TRUE(lizard);
    EXPECT_EQ(lizard->reducedSize(), 25);
    EXPECT_FALSE(MirrorSharing::forOrganism(robot("snake5"))); // nothing to share
    EXPECT_EQ(MirrorSharing::forOrganism(robot("s-shape"))->pairCount(), 1); // modules 2 and 4

    // cross: arm 1 (row 0, '^') and arm 5 (row 2, 'v') mirror each other.
    const Organism cross = robot("cross");
    const auto sharing = MirrorSharing::forOrganism(cross);
    ASSERT_TRUE(sharing);
    EXPECT_EQ(sharing->reducedSize(), 4 * 3 + 1);
    Eigen::VectorXd reduced(13);
    reduced << 0.1, 0.2, 0.3, 0.11, 0.21, 0.31, 0.12, 0.22, 0.32, 0.13, 0.23, 0.33, 1.0;
    const Eigen::VectorXd full = sharing->expand(reduced);
    ASSERT_EQ(full.size(), 15);
    EXPECT_EQ(full.segment<3>(0), reduced.segment<3>(0));  // module 1 leads
    EXPECT_EQ(full[12], full[0]);                           // module 5 shares f
    EXPECT_EQ(full[13], full[1]);                           // ... and A
    EXPECT_NEAR(full[14], full[2] + 1.0, 1e-15);            // its phase is offset
    EXPECT_EQ(full.segment<9>(3), reduced.segment<9>(3));   // the axis keeps its own
    EXPECT_TRUE(sharing->reduce(full).isApprox(reduced, 1e-15));

    // A yaw pair turns the other way in the mirror: pi more.
    const Organism yaw("yaw", "", {{1, 0, 0, {Direction::East, HingeKind::Yaw}}, {2, 0, 1, {Direction::East, HingeKind::Yaw}},
                                   {3, 1, 0, {Direction::East, HingeKind::Yaw}}, {4, 1, 1, {Direction::East, HingeKind::Yaw}}});
    const auto yawSharing = MirrorSharing::forOrganism(yaw);
    ASSERT_TRUE(yawSharing);
    Eigen::VectorXd yawReduced(7);
    yawReduced << 0.1, 0.2, 0.5, 0.1, 0.2, 0.7, 0.25;
    EXPECT_NEAR(yawSharing->expand(yawReduced)[8], 0.5 + 0.25 + std::numbers::pi, 1e-15);
}

TEST(MirrorSharing, ARunSearchesTheSmallerSpaceAndItsGaitHasEveryModule)
{
    EvaluationSettings settings;
    settings.duration = 1.0;
    const LocomotionProblem problem(robot("cross"), CpgKind::Sine, settings, SimConfig(), FailureTraining(), true);
    EXPECT_EQ(problem.bounds().dimension(), 13);
    MethodOptions options;
    options.structuredStarts = true; // the starts are reduced too
    Evaluator evaluator(2);
    OptimizationRun run(problem, "cmaes", 4, options);
    RunBudget budget;
    budget.iterations = 3;
    ASSERT_TRUE(run.run(evaluator, budget, {}));
    const Eigen::VectorXd best = problem.cpgParameters(run.optimizer().stats().best);
    ASSERT_EQ(best.size(), 15);
    EXPECT_EQ(best[12], best[0]);
    EXPECT_EQ(best[13], best[1]);
    // Scored again per module, the best gait has the fitness the run found.
    const Simulator simulator(problem.organism(), problem.config());
    EXPECT_EQ(evaluate(simulator, CpgKind::Sine, std::span<const double>(best.data(), 15), settings).fitness,
              run.optimizer().stats().bestFitness);
    EXPECT_THROW(LocomotionProblem(robot("snake5"), CpgKind::Sine, settings, SimConfig(), FailureTraining(), true),
                 std::invalid_argument);
    EXPECT_THROW(LocomotionProblem(robot("cross"), CpgKind::Nonlinear, settings, SimConfig(), FailureTraining(), true),
                 std::invalid_argument);
}
