// SPDX-License-Identifier: GPL-3.0-or-later
// Mirror sharing: mirrored modules found on the shipped robots, the reduced
// vector expanded to every module, and a run that searches the smaller box.
#include "cpg/cpg.h"
#include "optim/mirrorsharing.h"
#include "optim/optimizationrun.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <numbers>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

} // namespace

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
    EXPECT_DEATH(LocomotionProblem(robot("snake5"), CpgKind::Sine, settings, SimConfig(), FailureTraining(), true),
                 "broken precondition: .*no modules that mirror each other");
    EXPECT_DEATH(LocomotionProblem(robot("cross"), CpgKind::Nonlinear, settings, SimConfig(), FailureTraining(), true),
                 "broken precondition: .*sine CPG only");
}
