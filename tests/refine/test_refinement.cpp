// SPDX-License-Identifier: GPL-3.0-or-later
// Refinement in a few trials (docs/refinement.md): each method improves a
// detuned gait on the in-process MuJoCo robot, candidates depend only on the
// seed and the answers, and a run resumed from its record goes on exactly
// as the uninterrupted run.
#include "mujocoplant.h"

#include "gait/gait.h"
#include "refine/planttrial.h"
#include "refine/refinement.h"
#include "refine/refinementrecord.h"

#include "../support/simtestsupport.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include <cmath>

namespace loco {
namespace {

Gait referenceGait(const std::string &name)
{
    Result<Gait> gait = loadGaitFile(std::string(LOCO_SOURCE_DIR) + "/tests/data/reference-gaits/" + name + ".json");
    EXPECT_TRUE(gait) << (gait ? "" : gait.error().toString());
    return gait ? *gait : Gait{};
}

// The reference snake5 gait with every amplitude halved: it still crawls,
// at half its distance, so there is room to improve near the start.
Gait halvedSnake5()
{
    Gait gait = referenceGait("snake5");
    for (int i = 0; i < gait.moduleCount; ++i)
        gait.parameters[std::size_t(3 * i + 1)] *= 0.5;
    return gait;
}

// A smooth stand-in for a robot, for the tests of bookkeeping: the best
// gait is a fixed point away from the start.
double syntheticFitness(const std::vector<double> &p)
{
    double f = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        f -= (p[i] - 0.1 * double(i % 3)) * (p[i] - 0.1 * double(i % 3));
    return f;
}

std::vector<std::vector<double>> candidates(const Gait &start, const RefineSettings &settings)
{
    Refinement r(start, settings);
    std::vector<std::vector<double>> asked;
    while (auto p = r.next()) {
        asked.push_back(*p);
        r.report(syntheticFitness(*p));
    }
    return asked;
}

class EachMethod : public ::testing::TestWithParam<RefineMethod>
{
};

TEST_P(EachMethod, ImprovesAHalvedSnakeOnTheMujocoRobotWithinTwentyTrials)
{
    auto plant = MujocoPlant::create(test::robot("snake5"), SimConfig{});
    ASSERT_TRUE(plant) << plant.error().toString();
    const Gait start = halvedSnake5();
    PlantTrialSettings trial;
    trial.seconds = 5;
    RefineSettings settings;
    settings.method = GetParam();
    settings.trials = 20;
    Refinement r(start, settings);
    while (auto p = r.next()) {
        const TrialOutcome outcome = runPlantTrial(**plant, start.kind, *p, trial);
        r.report(outcome.fitness, outcome.motion);
    }
    ASSERT_EQ(r.trialsDone(), 20);
    const double startFitness = r.fitnessHistory().front();
    EXPECT_GT(startFitness, 0.2) << "the halved gait should still crawl forward";
    // 5 % more than the start: more than the emulator's deterministic
    // trials can give by chance, less than every method reached here.
    EXPECT_GT(*r.bestFitness(), startFitness * 1.05) << refineMethodName(GetParam());
    EXPECT_GT(r.bestTrial(), 0);
    // The refined gait is the best trial's, and it walks as far again.
    const Gait refined = r.refinedGait("emulate mujoco", trial.seconds);
    EXPECT_EQ(runPlantTrial(**plant, start.kind, refined.parameters, trial).fitness, *r.bestFitness());
    ASSERT_TRUE(refined.refinement);
    EXPECT_EQ(refined.refinement->trials.size(), 20u);
    EXPECT_EQ(refined.refinement->startGaitHash, Refinement::gaitHash(start));
}

TEST_P(EachMethod, SameSeedAndAnswersGiveTheSameCandidates)
{
    RefineSettings settings;
    settings.method = GetParam();
    settings.trials = 25;
    settings.seed = 7;
    const auto first = candidates(halvedSnake5(), settings);
    const auto second = candidates(halvedSnake5(), settings);
    ASSERT_GE(first.size(), 10u);
    EXPECT_EQ(first, second);
    EXPECT_EQ(first.front(), halvedSnake5().parameters) << "trial 0 is the start gait itself";
    for (const auto &p : first)
        EXPECT_NE(p, std::vector<double>{}) << "every candidate is a full parameter vector";
}

TEST_P(EachMethod, ResumedFromItsRecordContinuesAsTheUninterruptedRun)
{
    QTemporaryDir dir;
    RefineSettings settings;
    settings.method = GetParam();
    settings.trials = 18;
    settings.seed = 3;
    const Gait start = halvedSnake5();
    const auto whole = candidates(start, settings);
    ASSERT_EQ(whole.size(), 18u);

    // Stopped after 7 trials of the same budget (Ctrl-C), or a finished run
    // of 7 trials given a larger budget: the record holds 7 either way.
    for (const int partBudget : {18, 7}) {
        SCOPED_TRACE(partBudget);
        const std::string path = dir.filePath(QStringLiteral("run%1.jsonl").arg(partBudget)).toStdString();
        {
            RefineSettings part = settings;
            part.trials = partBudget;
            Refinement r(start, part);
            Result<RefinementRecord> record = RefinementRecord::create(path, r.header("test", 5));
            ASSERT_TRUE(record);
            for (int i = 0; i < 7; ++i) {
                const auto p = r.next();
                ASSERT_TRUE(p);
                const double f = syntheticFitness(*p);
                r.report(f);
                ASSERT_TRUE(record->append({*p, f, {}, "t"}));
            }
        } // the refinement (and BOBYQA's worker thread) ends here
        Result<RefinementRecord> loaded = RefinementRecord::load(path);
        ASSERT_TRUE(loaded) << loaded.error().toString();
        ASSERT_EQ(loaded->trials().size(), 7u);
        Refinement resumed(start, settings);
        ASSERT_TRUE(resumed.replay(loaded->trials(), path));
        std::vector<std::vector<double>> asked(whole.begin(), whole.begin() + 7);
        while (auto p = resumed.next()) {
            asked.push_back(*p);
            resumed.report(syntheticFitness(*p));
        }
        EXPECT_EQ(asked, whole);
    }
}

INSTANTIATE_TEST_SUITE_P(Refine, EachMethod,
                         ::testing::Values(RefineMethod::Cmaes, RefineMethod::Bobyqa, RefineMethod::Lipo),
                         [](const auto &info) { return std::string(refineMethodName(info.param)); });

TEST(Refinement, AnotherSeedGivesOtherCandidates)
{
    RefineSettings a;
    a.trials = 12;
    RefineSettings b = a;
    b.seed = 2;
    EXPECT_NE(candidates(halvedSnake5(), a), candidates(halvedSnake5(), b));
}

TEST(Refinement, ReplayRefusesARecordOfAnotherRun)
{
    const Gait start = halvedSnake5();
    RefineSettings settings;
    settings.trials = 10;
    Refinement made(start, settings);
    std::vector<RecordedTrial> trials;
    for (int i = 0; i < 4; ++i) {
        const auto p = made.next();
        made.report(syntheticFitness(*p));
        trials.push_back({*p, syntheticFitness(*p), {}, ""});
    }
    RefineSettings other = settings;
    other.seed = 99;
    Refinement resumed(start, other);
    const Result<void> replayed = resumed.replay(trials, "run.jsonl");
    ASSERT_FALSE(replayed);
    // Trial 0 (the start) matches whatever the seed; trial 1 is the first the seed decides.
    EXPECT_EQ(replayed.error().toString().rfind("run.jsonl:3:1: trial 1 is not the candidate", 0), 0u)
        << replayed.error().toString();
}

TEST(RefinementRecord, ALastLineCutShortIsLeftOutAndAFaultElsewhereIsLocated)
{
    QTemporaryDir dir;
    const std::string path = dir.filePath(QStringLiteral("r.jsonl")).toStdString();
    RefinementHeader header{"cmaes", 1, "all", 0.1, 10, 5, "robot", "abc"};
    Result<RefinementRecord> record = RefinementRecord::create(path, header);
    ASSERT_TRUE(record);
    ASSERT_TRUE(record->append({{0.1, 0.2, 0.3}, 1.5, {0.15, 0, 0}, "t0"}));
    ASSERT_TRUE(record->append({{0.1, 0.25, 0.3}, 1.75, {0.175, 0, 0}, "t1"}));
    QFile file(QString::fromStdString(path));
    ASSERT_TRUE(file.open(QIODevice::Append));
    file.write("{\"parameters\":[0.1,0.2");
    file.close();
    Result<RefinementRecord> loaded = RefinementRecord::load(path);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    EXPECT_EQ(loaded->header(), header);
    ASSERT_EQ(loaded->trials().size(), 2u);
    EXPECT_EQ(loaded->trials()[1].parameters, (std::vector<double>{0.1, 0.25, 0.3}));
    EXPECT_EQ(loaded->trials()[1].fitness, 1.75);

    ASSERT_TRUE(file.open(QIODevice::Append));
    file.write("\n{\"fitness\":1}\n");
    file.close();
    const Result<RefinementRecord> broken = RefinementRecord::load(path);
    ASSERT_FALSE(broken);
    EXPECT_EQ(broken.error().line, 4);
    EXPECT_EQ(broken.error().file, path);
}

TEST(Refinement, TheRefinedGaitKeepsItsTrialsThroughItsFile)
{
    RefineSettings settings;
    settings.trials = 6;
    Gait start = halvedSnake5();
    start.training = TrainingRecord{"all:1", "sum", {FailureScenario{}}};
    Refinement r(start, settings);
    while (auto p = r.next())
        r.report(syntheticFitness(*p), Motion{0.01, 0, 0});
    const Gait refined = r.refinedGait("tcp://127.0.0.1:1", 5);
    Result<Gait> back = gaitFromJson(gaitToJson(refined), "g.json");
    ASSERT_TRUE(back) << back.error().toString();
    ASSERT_TRUE(back->refinement);
    EXPECT_EQ(*back->refinement, *refined.refinement);
    EXPECT_EQ(back->parameters, r.bestParameters());
    EXPECT_FALSE(back->fitness) << "the simulated fitness no longer holds for a refined gait";
    EXPECT_FALSE(back->training) << "nor what that fitness was measured under";
    EXPECT_EQ(back->refinement->startGaitHash, Refinement::gaitHash(start));
}

} // namespace
} // namespace loco
