// SPDX-License-Identifier: GPL-3.0-or-later
// Fitness tasks: Eq. 4.1 in module lengths, the task signs, motion (docs/simulation.md).
#include "../support/simtestsupport.h"

#include "fitness/task.h"

using namespace loco;

using loco::test::kCrossCentres;
using loco::test::rotated;

TEST(TaskFitness, ForwardIsEquation41InModuleLengths)
{
    // 0.3 m with 10 cm modules is 3 module lengths; the heading term stays in radians.
    const Motion m{0.3, 0.1, -0.05};
    EXPECT_NEAR(taskFitness(Task::Forward, m, {}, 0.1), 3.0 - 2 * 0.05, 1e-12);
    EXPECT_NEAR(taskFitness(Task::Backward, m, {}, 0.1), -3.0 - 2 * 0.05, 1e-12);
    EXPECT_NEAR(taskFitness(Task::Forward, m, {2.0, 0.5}, 0.1), 6.0 - 0.025, 1e-12);
    // A robot of 20 cm cubes covers half as many module lengths.
    EXPECT_NEAR(taskFitness(Task::Forward, m, {}, 0.2), 1.5 - 2 * 0.05, 1e-12);
}

TEST(TaskFitness, RotateTasksHaveTheDocumentedSign)
{
    const Motion ccw{0.0, 0.0, 0.5}; // turned counter-clockwise on the spot
    EXPECT_GT(taskFitness(Task::RotateLeft, ccw, {}, 0.1), 0);
    EXPECT_LT(taskFitness(Task::RotateRight, ccw, {}, 0.1), 0);
    EXPECT_DOUBLE_EQ(taskFitness(Task::RotateLeft, ccw, {}, 0.1), 1.0);
    const Motion cw{0.03, 0.04, -0.5}; // drifted 0.05 m, half a module length
    EXPECT_NEAR(taskFitness(Task::RotateRight, cw, {}, 0.1), 1.0 - 0.5, 1e-12);
    EXPECT_NEAR(taskFitness(Task::RotateLeft, cw, {}, 0.1), -1.0 - 0.5, 1e-12);
}

TEST(TaskFitness, MeasureMotionAveragesModules)
{
    const Motion m = measureMotion(kCrossCentres, rotated(kCrossCentres, 0, {0.2, -0.1, 0}), 0.1);
    EXPECT_NEAR(m.dx, 0.2, 1e-15);
    EXPECT_NEAR(m.dy, -0.1, 1e-15);
    EXPECT_EQ(m.dheading, 0.1);
}

TEST(TaskNames, RoundTripAndAcceptTheAssignmentNames)
{
    for (Task t : {Task::Forward, Task::Backward, Task::RotateLeft, Task::RotateRight})
        EXPECT_EQ(taskFromName(taskName(t)), t);
    EXPECT_EQ(taskFromName("move-forward"), Task::Forward);
    EXPECT_FALSE(taskFromName("sideways"));
}
