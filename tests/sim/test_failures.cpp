// SPDX-License-Identifier: GPL-3.0-or-later
// Failure scenarios written as MODULE:STATE[=VALUE],...
#include "../support/simtestsupport.h"

#include "sim/failurescenario.h"

using namespace loco;

TEST(FailureScenario, ParsesEveryState)
{
    const auto s = FailureScenario::parse("2:stuck=0,4:limp,5:weak=0.3,1:stuck=-0.5", 5);
    ASSERT_TRUE(s) << s.error().message;
    EXPECT_EQ(s->failure(2), (ModuleFailure{ModuleHealth::Stuck, 0.0}));
    EXPECT_EQ(s->failure(4).health, ModuleHealth::Limp);
    EXPECT_EQ(s->failure(5), (ModuleFailure{ModuleHealth::Weak, 0.3}));
    EXPECT_EQ(s->failure(1).value, -0.5);
    EXPECT_EQ(s->failure(3).health, ModuleHealth::Healthy);
    EXPECT_EQ(FailureScenario::parse("3:stuck", 5)->failure(3), (ModuleFailure{ModuleHealth::Stuck, 0.0}));
}

TEST(FailureScenario, TextRoundTrips)
{
    const auto s = FailureScenario::parse("5:weak=0.25,2:stuck=0.125,4:limp", 5);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->toString(), "2:stuck=0.125,4:limp,5:weak=0.25");
    EXPECT_EQ(*FailureScenario::parse(s->toString(), 5), *s);
    EXPECT_TRUE(FailureScenario::parse("", 5)->isHealthy());
}

TEST(FailureScenario, ErrorsNameTheColumn)
{
    struct Case
    {
        const char *text;
        int column;
        const char *message;
    };
    const Case cases[] = {
        {"2:stuck=0,9:limp", 11, "module 9 does not exist (the robot has 5 modules)"},
        {"2:broken", 3, "unknown state 'broken' (expected healthy, stuck[=ANGLE], limp or weak=FRACTION)"},
        {"2:weak", 3, "weak needs the fraction of torque left, 0..1, e.g. weak=0.3"},
        {"2:weak=1.5", 8, "weak needs the fraction of torque left, 0..1, e.g. weak=0.3"},
        {"2:stuck=x", 9, "expected the stuck angle in radians, got 'x'"},
        {"2:stuck=3", 9, "a hinge can be stuck only within -pi/2..pi/2 rad"},
        {"2:limp=1", 8, "'limp' takes no value"},
        {"x:limp", 1, "expected a module number before ':', got 'x'"},
        {"2:limp,2:stuck", 8, "module 2 is listed twice"},
        {"2", 1, "expected MODULE:STATE, e.g. 2:stuck=0, got '2'"},
    };
    for (const Case &c : cases) {
        const auto parsed = FailureScenario::parse(c.text, 5);
        ASSERT_FALSE(parsed) << c.text;
        EXPECT_EQ(parsed.error().column, c.column) << c.text;
        EXPECT_EQ(parsed.error().message, c.message) << c.text;
    }
}
