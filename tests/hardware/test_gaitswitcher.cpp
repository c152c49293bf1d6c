// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's gait library player alone: which gait a diagnosis calls for,
// what it reports, and that the targets never jump at a switch.
#include "hardware/gaitswitcher.h"
#include "librarytestsupport.h"
#include "hardware/motionlimiter.h"

#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace loco;
using namespace loco::librarytest;

namespace {

// Healthy, 2 stuck at 0, 2 stuck at 0.8, 4 limp; robust optional.
GaitLibrary library(const Organism &o, bool robust)
{
    GaitLibrary lib;
    lib.organismName = o.name();
    lib.organismHash = o.contentHash();
    lib.moduleCount = o.moduleCount();
    lib.entries.push_back({FailureScenario{}, sine(o, 0.4, 0.55, 0.7), {}, {}});
    lib.entries.push_back({scenario("2:stuck=0"), sine(o, 0.4, 0.4, 2.0), {}, {}});
    lib.entries.push_back({scenario("2:stuck=0.8"), sine(o, 0.3, 0.5, -1.0), {}, {}});
    lib.entries.push_back({scenario("4:limp"), sine(o, 0.45, 0.3, 3.0), {}, {}});
    if (robust)
        lib.robust = sine(o, 0.35, 0.45, 1.5);
    return lib;
}

} // namespace

TEST(GaitSwitcher, ChoosesTheEntryOfTheDiagnosedScenarioElseRobustElseKeeps)
{
    const Organism o = robot("snake5");
    GaitSwitcher withRobust(library(o, true), 3.0);
    // A stuck angle matches within the tolerance, the closest entry wins.
    EXPECT_EQ(withRobust.choose(scenario("2:stuck=0.05")).entryIndex, 1);
    EXPECT_EQ(withRobust.choose(scenario("2:stuck=0.05")).choice, SwitchChoice::Entry);
    EXPECT_EQ(withRobust.choose(scenario("2:stuck=0.7")).entryIndex, 2);
    EXPECT_EQ(withRobust.choose(scenario("4:limp")).entryIndex, 3);
    EXPECT_EQ(withRobust.choose(FailureScenario{}).entryIndex, 0);
    // Out of tolerance, another mode, another module or one more failure: no entry.
    for (const char *text : {"2:stuck=0.4", "2:limp", "3:stuck=0", "2:stuck=0,4:limp"}) {
        const SwitchDecision d = withRobust.choose(scenario(text));
        EXPECT_EQ(d.choice, SwitchChoice::Robust) << text;
        EXPECT_NE(d.note.find("no library gait for"), std::string::npos) << d.note;
    }
    GaitSwitcher without(library(o, false), 3.0);
    const SwitchDecision kept = without.choose(scenario("3:stuck=0"));
    EXPECT_EQ(kept.choice, SwitchChoice::Kept);
    EXPECT_NE(kept.note.find("keeps the current gait"), std::string::npos) << kept.note;
}

TEST(GaitSwitcher, ReportsOnlyWhenTheChoiceOrTheDiagnosedModesChange)
{
    const Organism o = robot("snake5");
    const GaitLibrary lib = library(o, true);
    GaitSwitcher s(library(o, true), 3.0);
    EXPECT_EQ(s.current().parameters, lib.entries[0].gait.parameters);
    EXPECT_FALSE(s.update(1000000, 1.0, FailureScenario{})); // healthy from the start: nothing to say

    auto e = s.update(5400000, 5.4, scenario("2:stuck=0.02"));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->robotTimeUs, 5400000u);
    EXPECT_EQ(e->choice, SwitchChoice::Entry);
    EXPECT_EQ(e->entryIndex, 1);
    EXPECT_EQ(e->scenario, scenario("2:stuck=0.02").toString());
    EXPECT_EQ(s.current().parameters, lib.entries[1].gait.parameters);
    // The estimate wanders a little: the same diagnosis, no new report.
    EXPECT_FALSE(s.update(5410000, 5.41, scenario("2:stuck=0.03")));
    EXPECT_FALSE(s.update(5420000, 5.42, scenario("2:stuck=0.01")));

    // A second failure: no entry, the robust gait, said once.
    e = s.update(12000000, 12.0, scenario("2:stuck=0.02,4:limp"));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->choice, SwitchChoice::Robust);
    EXPECT_EQ(s.current().parameters, lib.robust->parameters);
    EXPECT_FALSE(s.update(12010000, 12.01, scenario("2:stuck=0.025,4:limp")));

    // Unmatched scenarios under the same robust choice still report a change of modes.
    e = s.update(13000000, 13.0, scenario("3:stuck=0,4:limp"));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->choice, SwitchChoice::Robust);

    s.restart();
    EXPECT_EQ(s.current().parameters, lib.entries[0].gait.parameters);
}

TEST(GaitSwitcher, BlendsFromTheCurrentTargetsWithoutAJumpBeyondTheMotionLimiter)
{
    const Organism o = robot("snake5");
    const double maxSlew = 3.0, dt = 0.005;
    const GaitLibrary lib = library(o, true);
    GaitSwitcher s(library(o, true), maxSlew);
    const std::size_t n = std::size_t(o.moduleCount());
    // The gaits themselves move at most 2π·f·A ≈ 1.9 rad/s; the blend must add no more than the rest.
    double ownRate = 0;
    for (const Gait *g : {&lib.entries[0].gait, &lib.entries[1].gait, &lib.entries[2].gait, &lib.entries[3].gait,
                          &*lib.robust})
        for (std::size_t i = 0; i < n; ++i)
            ownRate = std::max(ownRate, 2 * M_PI * g->parameters[3 * i] * g->parameters[3 * i + 1]);
    ASSERT_LT(ownRate, 0.5 * maxSlew + 1e-9);

    const std::vector<std::pair<double, const char *>> diagnoses = {
        {3.0, "2:stuck=0"}, {3.2, "2:stuck=0.8"}, {7.0, "2:stuck=0.8,4:limp"}, {7.1, "4:limp"}, {11.0, ""}};
    std::vector<double> previous(n), now(n);
    s.targets(0, previous);
    MotionLimiter limiter(o.moduleCount(), 1.5707963267948966, maxSlew);
    limiter.hold(previous); // the motion under way, not its start from rest
    double worstStep = 0, worstLag = 0;
    int switches = 0;
    std::size_t next = 0;
    for (int k = 1; k <= int(15.0 / dt); ++k) {
        const double t = k * dt;
        if (next < diagnoses.size() && t >= diagnoses[next].first - 1e-9) {
            const auto before = s.current().parameters;
            if (s.update(std::uint64_t(t * 1e6), t, scenario(diagnoses[next].second)) && s.current().parameters != before)
                ++switches;
            ++next;
        }
        s.targets(t, now);
        limiter.apply(now, dt);
        for (std::size_t i = 0; i < n; ++i) {
            worstStep = std::max(worstStep, std::fabs(now[i] - previous[i]));
            // The limiter never has to hold a target back: the commands follow the blend exactly.
            worstLag = std::max(worstLag, std::fabs(limiter.commands()[i] - now[i]));
        }
        previous = now;
    }
    EXPECT_EQ(switches, 5);
    EXPECT_LE(worstStep, maxSlew * dt * (1 + 1e-9));
    EXPECT_LT(worstLag, 1e-12);
    // After the last blend it plays the healthy gait exactly.
    std::vector<double> healthy(n);
    GaitSwitcher fresh(library(o, true), maxSlew);
    fresh.targets(15.0, healthy);
    for (std::size_t i = 0; i < n; ++i)
        EXPECT_DOUBLE_EQ(now[i], healthy[i]);
}
