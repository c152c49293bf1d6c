// SPDX-License-Identifier: GPL-3.0-or-later
// The organism heading the simulator measures (docs/simulation.md).
#include "../support/simtestsupport.h"

#include "sim/heading.h"

using namespace loco;

using loco::test::kCrossCentres;
using loco::test::rotated;

TEST(Heading, CounterClockwiseIsPositiveForAnyShape)
{
    for (double angle : {0.3, -0.7, 2.5, -3.0})
        EXPECT_NEAR(headingBetween(kCrossCentres, rotated(kCrossCentres, angle, {1.0, -2.0, 0})), angle, 1e-12) << angle;
    const std::vector<Eigen::Vector3d> snake{{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}};
    EXPECT_NEAR(headingBetween(snake, rotated(snake, 0.4, {0.5, 0, 0})), 0.4, 1e-12);
    EXPECT_EQ(headingBetween(snake, snake), 0.0);
}

TEST(Heading, UnwrapsOverSeveralTurns)
{
    double unwrapped = 0;
    for (int step = 1; step <= 100; ++step) {
        const double total = 0.2 * step; // 20 rad, over three turns
        unwrapped = unwrapAngle(unwrapped, headingBetween(kCrossCentres, rotated(kCrossCentres, total, {0, 0, 0})));
    }
    EXPECT_NEAR(unwrapped, 20.0, 1e-9);
}
