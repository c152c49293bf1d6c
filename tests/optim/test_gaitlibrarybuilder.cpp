// SPDX-License-Identifier: GPL-3.0-or-later
// The gait library builder on the real simulator: its scenarios and modes,
// bit-identical libraries on 1 and 2 threads and in another order, a
// cancelled build resumed to the same library, and each scenario's gait at
// least as good as the healthy gait under that scenario.
#include "gait/gaitlibrary.h"
#include "optim/gaitlibrarybuilder.h"
#include "organism/gridfile.h"

#include <gtest/gtest.h>

#include <set>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR) + "/robots/" + name + ".grid").organism;
}

std::vector<std::string> texts(const std::vector<FailureScenario> &scenarios)
{
    std::vector<std::string> out;
    for (const FailureScenario &s : scenarios)
        out.push_back(s.toString());
    return out;
}

// A small library: snake3, every module stuck at 0, 4 s gaits, a budget of
// a few CMA-ES generations per scenario.
LibrarySettings small()
{
    LibrarySettings s;
    s.evaluationsPerScenario = 30;
    s.seconds = 4;
    s.seed = 7;
    return s;
}

const auto always = [](const LibraryProgress &) { return true; };

} // namespace

TEST(GaitLibraryBuilder, FailureModesParseAndNameTheirColumn)
{
    const auto modes = parseFailureModes("stuck=0,limp,weak=0.3,stuck=0.5");
    ASSERT_TRUE(modes) << modes.error().toString();
    ASSERT_EQ(modes->size(), 4u);
    EXPECT_EQ((*modes)[0], (ModuleFailure{ModuleHealth::Stuck, 0.0}));
    EXPECT_EQ((*modes)[1], (ModuleFailure{ModuleHealth::Limp, 0.0}));
    EXPECT_EQ((*modes)[2], (ModuleFailure{ModuleHealth::Weak, 0.3}));
    EXPECT_EQ((*modes)[3], (ModuleFailure{ModuleHealth::Stuck, 0.5}));
    EXPECT_EQ(failureModesText(*modes), "stuck=0,limp,weak=0.29999999999999999,stuck=0.5");
    EXPECT_EQ(parseFailureModes("stuck")->front(), (ModuleFailure{ModuleHealth::Stuck, 0.0}));

    const auto unknown = parseFailureModes("stuck=0,frozen");
    ASSERT_FALSE(unknown);
    EXPECT_EQ(unknown.error().column, 9);
    EXPECT_NE(unknown.error().message.find("'frozen'"), std::string::npos);
    EXPECT_FALSE(parseFailureModes("weak"));       // needs its fraction
    EXPECT_FALSE(parseFailureModes("healthy"));    // not a failure
    EXPECT_FALSE(parseFailureModes(""));
    const auto twice = parseFailureModes("limp,stuck,stuck=0");
    ASSERT_FALSE(twice);
    EXPECT_EQ(twice.error().column, 12);
    EXPECT_NE(twice.error().message.find("twice"), std::string::npos);
}

TEST(GaitLibraryBuilder, SingleAndPairScenariosOfEveryMode)
{
    const Organism snake4 = robot("snake4");
    LibrarySettings s;
    EXPECT_EQ(texts(libraryScenarios(snake4, s)),
              (std::vector<std::string>{"", "1:stuck=0", "2:stuck=0", "3:stuck=0", "4:stuck=0"}));

    s.modes = *parseFailureModes("stuck=0,limp");
    const auto two = texts(libraryScenarios(snake4, s));
    ASSERT_EQ(two.size(), 1u + 4 * 2);
    EXPECT_EQ(std::vector<std::string>(two.begin(), two.begin() + 4),
              (std::vector<std::string>{"", "1:stuck=0", "1:limp", "2:stuck=0"}));

    s.failures = "pairs";
    const auto pairs = libraryScenarios(snake4, s);
    // healthy, 4 modules x 2 modes, C(4, 2) pairs x 2 x 2 modes.
    ASSERT_EQ(pairs.size(), 1u + 8 + 6 * 4);
    EXPECT_EQ(pairs[9].toString(), "1:stuck=0,2:stuck=0");
    EXPECT_EQ(pairs[10].toString(), "1:stuck=0,2:limp");
    EXPECT_EQ(pairs[11].toString(), "1:limp,2:stuck=0");
    EXPECT_EQ(pairs.back().toString(), "3:limp,4:limp");
    const auto all = texts(pairs);
    EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), all.size()); // no scenario twice

    s.modes = {ModuleFailure{ModuleHealth::Stuck, 0.0}};
    EXPECT_EQ(libraryScenarios(snake4, s).size(), 1u + 4 + 6);
}

TEST(GaitLibraryBuilder, BadSettingsNameTheirOption)
{
    const Organism snake3 = robot("snake3");
    LibrarySettings s;
    EXPECT_TRUE(checkLibrarySettings(snake3, s));
    s.failures = "triples";
    EXPECT_EQ(checkLibrarySettings(snake3, s).error().file, "--failures");
    s = LibrarySettings();
    s.modes.clear();
    EXPECT_EQ(checkLibrarySettings(snake3, s).error().file, "--modes");
    s = LibrarySettings();
    s.evaluationsPerScenario = 0;
    EXPECT_EQ(checkLibrarySettings(snake3, s).error().file, "--evaluations");
    s = LibrarySettings();
    s.seconds = 0;
    EXPECT_EQ(checkLibrarySettings(snake3, s).error().file, "--seconds");
}

TEST(GaitLibraryBuilder, SeedsDependOnTheScenarioAlone)
{
    EXPECT_EQ(scenarioSeed(7, "2:stuck=0"), scenarioSeed(7, "2:stuck=0"));
    EXPECT_NE(scenarioSeed(7, "2:stuck=0"), scenarioSeed(7, "3:stuck=0"));
    EXPECT_NE(scenarioSeed(7, "2:stuck=0"), scenarioSeed(8, "2:stuck=0"));
    EXPECT_NE(scenarioSeed(7, ""), scenarioSeed(7, "robust"));
}

TEST(GaitLibraryBuilder, SameLibraryOnOneAndTwoThreadsAndInAnotherOrder)
{
    const Organism snake3 = robot("snake3");
    const LibrarySettings s = small();
    ASSERT_TRUE(checkLibrarySettings(snake3, s));
    Evaluator one(1), two(2);
    std::vector<std::string> units;
    const auto a = buildGaitLibrary(snake3, s, one, [&](const LibraryProgress &p) {
        if (units.empty() || units.back() != p.scenario)
            units.push_back(p.scenario);
        EXPECT_EQ(p.scenarioCount, 6);
        return true;
    });
    ASSERT_TRUE(a);
    EXPECT_EQ(units, (std::vector<std::string>{"healthy", "1:stuck=0", "2:stuck=0", "3:stuck=0", "robust", "scoring"}));
    const auto b = buildGaitLibrary(snake3, s, two, always);
    ASSERT_TRUE(b);
    const std::string json = gaitLibraryToJson(*a);
    EXPECT_EQ(gaitLibraryToJson(*b), json);

    ASSERT_EQ(a->entries.size(), 4u);
    EXPECT_TRUE(a->entries[0].scenario.isHealthy());
    ASSERT_TRUE(a->robust);
    EXPECT_EQ(a->robust->training->scenarios, libraryScenarios(snake3, s));
    EXPECT_EQ(a->robust->training->aggregate, "mean");
    for (const GaitLibraryEntry &e : a->entries) {
        EXPECT_EQ(e.gait.failures, e.scenario);
        EXPECT_TRUE(e.gait.fitness && e.healthyFitness && e.robustFitness);
        EXPECT_GE(*e.gait.provenance.trueEvaluations, s.evaluationsPerScenario);
    }
    EXPECT_EQ(a->entries[0].healthyFitness, a->entries[0].gait.fitness); // the healthy gait scored again

    // The last scenario computed first (given), the others after it: the
    // same library, since each scenario's seed is its own.
    GaitLibrary last = *a;
    last.entries.erase(last.entries.begin(), last.entries.end() - 1);
    last.robust.reset();
    const auto c = buildGaitLibrary(snake3, s, two, always, &last);
    ASSERT_TRUE(c);
    EXPECT_EQ(gaitLibraryToJson(*c), json);
}

TEST(GaitLibraryBuilder, CancelledBuildResumesToTheSameLibrary)
{
    const Organism snake3 = robot("snake3");
    const LibrarySettings s = small();
    Evaluator evaluator(2);
    const auto whole = buildGaitLibrary(snake3, s, evaluator, always);
    ASSERT_TRUE(whole);

    // Cancel in the middle of the third scenario's run, keeping what the
    // builder handed over when the second finished (as the CLI does).
    std::optional<GaitLibrary> kept;
    int calls = 0;
    const auto cancelled = buildGaitLibrary(snake3, s, evaluator, [&](const LibraryProgress &p) {
        if (p.finished)
            kept = *p.finished;
        return !(p.scenarioIndex == 2 && ++calls == 2);
    });
    EXPECT_FALSE(cancelled);
    ASSERT_TRUE(kept);
    ASSERT_EQ(kept->entries.size(), 2u);
    EXPECT_FALSE(kept->robust);
    // The partial library goes through its file format, as it does on disk.
    const auto reread = gaitLibraryFromJson(gaitLibraryToJson(*kept), "partial.json");
    ASSERT_TRUE(reread);
    EXPECT_TRUE(checkResumable(*reread, snake3, s, "partial.json"));
    LibrarySettings other = s;
    other.seed = 8;
    EXPECT_FALSE(checkResumable(*reread, snake3, other, "partial.json"));
    EXPECT_FALSE(checkResumable(*reread, robot("snake4"), s, "partial.json"));

    int optimised = 0;
    const auto resumed = buildGaitLibrary(
        snake3, s, evaluator,
        [&](const LibraryProgress &p) {
            optimised += p.finished ? 1 : 0;
            return true;
        },
        &*reread);
    ASSERT_TRUE(resumed);
    EXPECT_EQ(optimised, 3); // the third and fourth entries and the robust gait; the first two were kept
    EXPECT_EQ(gaitLibraryToJson(*resumed), gaitLibraryToJson(*whole));
}

// Measured before asserting (seed 7, 30 evaluations per scenario, 4 s):
// each stuck module's own gait beats the healthy gait kept under that
// failure; the healthy entry is the healthy gait itself.
TEST(GaitLibraryBuilder, EachScenarioGaitAtLeastMatchesTheHealthyGaitUnderItsScenario)
{
    const Organism snake3 = robot("snake3");
    Evaluator evaluator(2);
    const auto library = buildGaitLibrary(snake3, small(), evaluator, always);
    ASSERT_TRUE(library);
    for (const GaitLibraryEntry &e : library->entries)
        EXPECT_GE(*e.gait.fitness, *e.healthyFitness) << e.scenario.toString();
}
