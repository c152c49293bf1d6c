// SPDX-License-Identifier: GPL-3.0-or-later
// The rigid-body layout built from a grid: halves, merged parts, hinges.
#include "../support/simtestsupport.h"
#include "sim/robotmodel.h"

using namespace loco;
using loco::test::fromGrid;
using loco::test::robot;

TEST(RobotModel, Snake5IsSixPartsFiveHingesSixBoxes)
{
    const RobotModel model = buildRobotModel(robot("snake5"), 0.1);
    EXPECT_EQ(model.halves.size(), 10u);
    EXPECT_EQ(model.parts.size(), 6u);
    EXPECT_EQ(model.hinges.size(), 5u);
    EXPECT_EQ(model.boxes.size(), 6u);
    for (const HingeSpec &h : model.hinges) {
        EXPECT_FALSE(h.locked);
        EXPECT_NE(h.bodyPart, h.headPart);
    }
    // Module 2's head half and module 3's body half are one rigid part.
    EXPECT_EQ(model.hinges[1].headPart, model.hinges[2].bodyPart);
}

TEST(RobotModel, HalvesSplitAcrossTheHeadDirection)
{
    const RobotModel model = buildRobotModel(fromGrid("^\n"), 0.1);
    ASSERT_EQ(model.halves.size(), 2u);
    const HalfBox &body = model.halves[0], &head = model.halves[1];
    EXPECT_FALSE(body.head);
    EXPECT_TRUE(head.head);
    EXPECT_DOUBLE_EQ(head.centre.y(), 0.025);
    EXPECT_DOUBLE_EQ(body.centre.y(), -0.025);
    EXPECT_DOUBLE_EQ(head.size.y(), 0.05);
    EXPECT_DOUBLE_EQ(head.size.x(), 0.1);
    EXPECT_DOUBLE_EQ(head.centre.z(), 0.05);
    EXPECT_EQ(model.hinges[0].axis, Eigen::Vector3d(1, 0, 0));
}

TEST(RobotModel, ModulesSitOnTheGridWithRowsAlongMinusY)
{
    const Organism cross = robot("cross");
    const RobotModel model = buildRobotModel(cross, 0.1);
    EXPECT_EQ(model.hinges[0].anchor, Eigen::Vector3d(0.1, 0.0, 0.05));  // row 0, col 1
    EXPECT_EQ(model.hinges[2].anchor, Eigen::Vector3d(0.1, -0.1, 0.05)); // centre
    EXPECT_EQ(model.hinges[4].anchor, Eigen::Vector3d(0.1, -0.2, 0.05));
    EXPECT_TRUE(model.docked[1][3]);
    EXPECT_TRUE(model.docked[2][3]);
    EXPECT_FALSE(model.docked[1][2]);
}

TEST(RobotModel, ClosedLoopLocksHinges)
{
    // Module 1's head docks to 2, its body to 3, and 2-4-3 are one rigid
    // body: the loop ties both halves of module 1 together.
    const RobotModel model = buildRobotModel(fromGrid(">^\n<v\n"), 0.1);
    EXPECT_TRUE(model.hinges[0].locked);
    EXPECT_FALSE(model.hinges[1].locked);
    EXPECT_FALSE(model.hinges[2].locked);
    EXPECT_FALSE(model.hinges[3].locked);
    // Two modules side by side with their heads out: a plain pair, no loop.
    EXPECT_FALSE(buildRobotModel(fromGrid("<>\n"), 0.1).hinges[0].locked);
}

TEST(RobotModel, EveryShippedRobotHasOneHingePerModule)
{
    for (const char *name : loco::test::kShippedRobots) {
        const Organism organism = robot(name);
        const RobotModel model = buildRobotModel(organism, 0.1);
        EXPECT_EQ(model.moduleCount(), organism.moduleCount()) << name;
        EXPECT_LE(model.boxes.size(), model.halves.size()) << name;
        EXPECT_EQ(model.parts.size(), static_cast<std::size_t>(organism.moduleCount() + 1)) << name
            << ": a tree of m modules is m + 1 rigid parts";
    }
}
