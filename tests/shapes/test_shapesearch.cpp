// SPDX-License-Identifier: GPL-3.0-or-later
// The shape search on the real simulator with tiny budgets: the same
// ranking on one and two threads and after a resume, shapes that do not
// move dropped, successive halving promoting the better half.
#include "optim/failurematrix.h"
#include "optim/failuretraining.h"
#include "optim/optimizationrequest.h"
#include "optim/optimizationrun.h"
#include "shapes/shapesearch.h"
#include "shapetestsupport.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

namespace loco {
namespace {

// Two pitching modules: a dozen robots, every one scored (exhaustive).
ShapeSearchSettings tiny()
{
    ShapeSearchSettings s;
    s.modules = 2;
    s.orientations = *OrientationSet::parse("><^v");
    s.firstBudget = 16;
    s.finalBudget = 64;
    s.population = 6;
    s.seconds = 2;
    s.seed = 5;
    s.dropBelow = 0;
    return s;
}

// Three modules of any orientation: hundreds of robots, so the search
// mutates instead of enumerating; `evaluations` over all shapes.
ShapeSearchSettings tinyEvolution(int population, long long evaluations)
{
    ShapeSearchSettings s = tiny();
    s.modules = 3;
    s.orientations = OrientationSet::all();
    s.population = population;
    s.totalEvaluations = evaluations;
    s.finalBudget = 32;
    return s;
}

// What a ranking is: every shape in its place with its score and gait.
struct Ranked
{
    std::string key;
    double score;
    long long evaluations;
    long long budget;
    bool dropped;
    std::vector<double> parameters;
    bool operator==(const Ranked &) const = default;
};

std::vector<Ranked> rankingOf(const ShapeSearch &search)
{
    std::vector<Ranked> out;
    for (const ShapeResult *s : search.ranking())
        out.push_back({s->key, s->score, s->evaluations, s->budget, s->dropped, s->gait.parameters});
    return out;
}

std::vector<Ranked> runToEnd(const ShapeSearchSettings &settings, int threads)
{
    Evaluator evaluator(threads);
    ShapeSearch search(settings, evaluator);
    EXPECT_TRUE(search.run({}));
    return rankingOf(search);
}

TEST(ShapeSearch, SettingsErrorsNameTheirOption)
{
    auto option = [](const ShapeSearchSettings &s) {
        const auto checked = checkShapeSearchSettings(s);
        return checked ? std::string() : checked.error().file;
    };
    ShapeSearchSettings s = tiny();
    EXPECT_EQ(option(s), "");
    s.modules = 65;
    EXPECT_EQ(option(s), "--modules");
    s = tiny();
    s.minModules = 3;
    EXPECT_EQ(option(s), "--min-modules");
    s = tiny();
    s.finalBudget = 8;
    EXPECT_EQ(option(s), "--final-budget");
    s = tiny();
    s.failures = "pairs";
    EXPECT_EQ(option(s), "--failures");
    s = tiny();
    s.failureWeight = 1.5;
    EXPECT_EQ(option(s), "--failure-weight");
    s = tiny();
    s.seconds = 0;
    EXPECT_EQ(option(s), "--seconds");
}

TEST(ShapeSearch, ContinuingAGaitSearchFromItsCheckpointEqualsOneLongerRun)
{
    // What successive halving relies on: a shape promoted from budget B to
    // 2B continues its own search and gets the gait one run of 2B gives.
    ShapeSearchSettings s = tiny();
    OptimizationRequest r;
    r.method = std::string(kDefaultMethod);
    r.structuredStarts = kDefaultStructuredStarts;
    r.seconds = 2;
    r.iterations = 0;
    r.evaluations = 60;
    r.seed = 11;
    const Organism snake("snake2", "", {Module{1, 0, 0, {}, 0, 0}, Module{2, 0, 1, {}, 0, 0}});
    Evaluator evaluator(2);
    auto problem = r.problem(snake);
    ASSERT_TRUE(problem) << problem.error().text().toStdString();
    OptimizationRun longer(*problem, r.method, r.seed, r.methodOptions());
    ASSERT_TRUE(longer.run(evaluator, RunBudget{0, 60, 0}, {}));
    OptimizationRun first(*problem, r.method, r.seed, r.methodOptions());
    ASSERT_TRUE(first.run(evaluator, RunBudget{0, 30, 0}, {}));
    const QJsonObject saved =
        QJsonDocument::fromJson(QJsonDocument(first.checkpoint()).toJson(QJsonDocument::Compact)).object();
    OptimizationRun continued(*problem, r.method, r.seed, r.methodOptions());
    ASSERT_TRUE(continued.restore(saved));
    ASSERT_TRUE(continued.run(evaluator, RunBudget{0, 60, 0}, {}));
    EXPECT_GT(first.iteration(), 0);
    EXPECT_LT(first.iteration(), longer.iteration());
    EXPECT_EQ(continued.iteration(), longer.iteration());
    EXPECT_EQ(continued.trueEvaluations(), longer.trueEvaluations());
    EXPECT_EQ(continued.optimizer().stats().bestFitness, longer.optimizer().stats().bestFitness);
    EXPECT_TRUE(continued.optimizer().stats().best == longer.optimizer().stats().best);
}

TEST(ShapeSearch, ScoresEveryRobotOnceWhenTheyFitAndRanksBestFirst)
{
    Evaluator evaluator(2);
    ShapeSearch search(tiny(), evaluator);
    EXPECT_TRUE(search.exhaustive());
    ASSERT_TRUE(search.run({}));
    const long long robots = countShapes(2, tiny().orientations, ShapeSymmetry::AlongAxis).robots;
    EXPECT_EQ(static_cast<long long>(search.shapes().size()), robots);
    std::set<std::string> keys;
    for (const ShapeResult &s : search.shapes()) {
        EXPECT_TRUE(keys.insert(s.key).second) << "scored twice: " << s.key;
        EXPECT_EQ(s.key, shapeKey(s.organism, ShapeSymmetry::AlongAxis));
        EXPECT_EQ(s.organism.name(), "shape-" + std::to_string(s.order));
        EXPECT_GE(s.evaluations, s.budget); // the iteration that crosses a budget completes
    }
    const auto ranking = search.ranking();
    for (std::size_t i = 1; i < ranking.size(); ++i) {
        if (ranking[i - 1]->dropped == ranking[i]->dropped) {
            EXPECT_GE(ranking[i - 1]->score, ranking[i]->score);
        }
    }
    EXPECT_EQ(search.levels(), (std::vector<long long>{16, 32, 64}));
}

TEST(ShapeSearch, BitIdenticalRankingOnOneAndTwoThreads)
{
    ShapeSearchSettings s = tiny();
    s.failures = "single";
    const std::vector<Ranked> one = runToEnd(s, 1);
    const std::vector<Ranked> two = runToEnd(s, 2);
    ASSERT_FALSE(one.empty());
    EXPECT_TRUE(one == two);
}

TEST(ShapeSearch, WithFailuresTheScoreWeighsHealthyAgainstTheWorstSingleFailure)
{
    ShapeSearchSettings s = tiny();
    s.failures = "single";
    s.failureWeight = 0.25;
    s.modulePenalty = 0.01;
    Evaluator evaluator(2);
    ShapeSearch search(s, evaluator);
    ASSERT_TRUE(search.run({}));
    for (const ShapeResult &r : search.shapes()) {
        ASSERT_TRUE(r.gait.training.has_value()) << r.key;
        EXPECT_EQ(r.gait.training->failures, "all:1");
        EXPECT_EQ(r.gait.training->aggregate, "min");
        // The gait simulated again under every single failure, apart from the search.
        const std::vector<FailureScenario> scenarios = stuckCombinations(2, 1);
        const auto v = fitnessUnderFailures(r.organism, r.gait, s.seconds, scenarios, evaluator);
        ASSERT_TRUE(v && v->size() == 3u);
        const std::size_t worst = (*v)[2] < (*v)[1] ? 2 : 1;
        EXPECT_DOUBLE_EQ(r.healthyFitness, (*v)[0]);
        EXPECT_DOUBLE_EQ(r.score, 0.75 * (*v)[0] + 0.25 * (*v)[worst] - 0.02) << r.key;
        EXPECT_EQ(r.worstFailure, scenarios[worst].toString());
        EXPECT_TRUE(r.worstFailureDx.has_value());
    }
}

TEST(ShapeSearch, EvolutionaryRankingBitIdenticalOnOneAndTwoThreads)
{
    const ShapeSearchSettings s = tinyEvolution(4, 300);
    Evaluator evaluator(1);
    EXPECT_FALSE(ShapeSearch(s, evaluator).exhaustive());
    const std::vector<Ranked> one = runToEnd(s, 1);
    const std::vector<Ranked> two = runToEnd(s, 2);
    ASSERT_GE(one.size(), 4u);
    EXPECT_TRUE(one == two);
}

TEST(ShapeSearch, EvolutionScoresEachRobotOnceAndCapsAFootprintPerGeneration)
{
    ShapeSearchSettings s = tinyEvolution(8, 500);
    s.minModules = 2;
    Evaluator evaluator(2);
    ShapeSearch search(s, evaluator);
    ASSERT_TRUE(search.run({}));
    ASSERT_GE(search.generation(), 2);
    std::set<std::string> keys;
    std::map<std::pair<int, std::string>, int> perFootprint;
    int children = 0;
    for (const ShapeResult &r : search.shapes()) {
        EXPECT_TRUE(keys.insert(r.key).second) << "scored twice: " << r.key;
        EXPECT_GE(r.organism.moduleCount(), 2);
        EXPECT_LE(r.organism.moduleCount(), 3);
        ++perFootprint[{r.generation, footprintKey(r.organism)}];
        if (r.origin == "random")
            continue;
        // "add of shape-3": a mutation of a shape scored before it.
        const auto of = r.origin.find(" of shape-");
        ASSERT_NE(of, std::string::npos) << r.origin;
        const std::string kind = r.origin.substr(0, of);
        EXPECT_TRUE(kind == "add" || kind == "remove" || kind == "move" || kind == "turn") << r.origin;
        EXPECT_LT(std::stoi(r.origin.substr(of + 10)), r.order) << r.origin;
        ++children;
    }
    EXPECT_GT(children, 0);
    for (const auto &[where, count] : perFootprint)
        EXPECT_LE(count, 2) << "generation " << where.first << ", footprint " << where.second;
}

// The start is scored first and keeps its own description; every
// other shape's description says where it came from, not the start's.
TEST(ShapeSearch, AStartIsScoredFirstAndItsChildrenDoNotInheritItsDescription)
{
    ShapeSearchSettings s = tinyEvolution(4, 200);
    s.start = test::shapeFromGrid("name: row\ndescription: Three in a row.\n>>>\n");
    Evaluator evaluator(2);
    ShapeSearch search(s, evaluator);
    ASSERT_TRUE(search.run({}));
    ASSERT_GE(search.shapes().size(), 3u);
    const ShapeResult &first = search.shapes().front();
    EXPECT_EQ(first.origin, "start");
    EXPECT_EQ(first.organism.description(), "Three in a row.");
    EXPECT_TRUE(first.organism.sameShape(canonicalShape(*s.start, symmetryFor(s.task))));
    for (std::size_t i = 1; i < search.shapes().size(); ++i) {
        const ShapeResult &r = search.shapes()[i];
        EXPECT_EQ(r.organism.description(),
                  "Shape search, generation " + std::to_string(r.generation) + ": " + r.origin + ".");
    }
}

TEST(ShapeSearch, RestoredStateRunsToTheSameRankingAsOneUninterruptedRun)
{
    ShapeSearchSettings s = tinyEvolution(4, 300);
    const std::vector<Ranked> whole = runToEnd(s, 2);

    // Stopped once after the third scored shape, once in the middle of a
    // shape's gait search; each time the state goes through its JSON text.
    for (const bool midShape : {false, true}) {
        Evaluator evaluator(2);
        QJsonObject state;
        {
            ShapeSearch first(s, evaluator);
            int scored = 0, iterations = 0;
            EXPECT_FALSE(first.run([&](const ShapeSearchEvent &e) {
                if (e.shape)
                    return ++scored < 3;
                // The third shape's first iteration: its budget is not spent yet.
                return !(midShape && scored == 2 && ++iterations == 1);
            }));
            EXPECT_EQ(first.shapes().size(), midShape ? 2u : 3u);
            state = QJsonDocument::fromJson(QJsonDocument(first.state()).toJson(QJsonDocument::Compact)).object();
        }
        ShapeSearch resumed(s, evaluator);
        ASSERT_TRUE(resumed.restore(state));
        EXPECT_TRUE(resumed.run({}));
        EXPECT_TRUE(rankingOf(resumed) == whole) << (midShape ? "stopped mid-shape" : "stopped between shapes");
    }

    // Another search's state is refused and changes nothing.
    Evaluator evaluator(1);
    ShapeSearch other(tiny(), evaluator);
    ShapeSearch source(s, evaluator);
    const auto refused = other.restore(source.state());
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("other settings"), std::string::npos) << refused.error().message;
    EXPECT_TRUE(other.shapes().empty());
}

TEST(ShapeSearch, ShapesThatDoNotMoveAreDroppedAndNeverPromoted)
{
    ShapeSearchSettings s = tiny();
    // The threshold between the least and the most distance made at the
    // first budget: some shapes fall under it, some do not.
    Evaluator evaluator(2);
    ShapeSearch probe(s, evaluator);
    std::map<std::string, double> firstDx;
    ASSERT_TRUE(probe.run([&](const ShapeSearchEvent &e) {
        if (e.shape && !e.promoted)
            firstDx[e.shape->key] = e.shape->healthyDx;
        return true;
    }));
    std::vector<double> dx;
    for (const auto &[key, value] : firstDx)
        dx.push_back(value);
    std::sort(dx.begin(), dx.end());
    ASSERT_GE(dx.size(), 4u);
    const double threshold = (dx[dx.size() / 2] + dx[dx.size() / 2 - 1]) / 2; // metres
    s.dropBelow = threshold / s.sim.moduleSize;

    ShapeSearch search(s, evaluator);
    ASSERT_TRUE(search.run({}));
    int dropped = 0;
    for (const ShapeResult &r : search.shapes()) {
        const bool under = firstDx.at(r.key) < threshold;
        EXPECT_EQ(r.dropped, under) << r.key;
        if (r.dropped) {
            ++dropped;
            EXPECT_EQ(r.budget, s.firstBudget) << "a dropped shape was promoted: " << r.key;
        }
    }
    EXPECT_GE(dropped, 1);
    EXPECT_LT(dropped, static_cast<int>(search.shapes().size()));
    bool seenDropped = false; // dropped shapes rank after every shape that moves
    for (const ShapeResult *r : search.ranking()) {
        EXPECT_FALSE(seenDropped && !r->dropped) << r->key;
        seenDropped = seenDropped || r->dropped;
    }
}

TEST(ShapeSearch, SuccessiveHalvingPromotesOnlyTheBetterHalf)
{
    // One generation holds every robot, so each level's promotions are the
    // better half of that level (by the score there), once and for all.
    ShapeSearchSettings s = tiny();
    s.population = 64;
    Evaluator evaluator(2);
    ShapeSearch search(s, evaluator);
    std::map<std::string, std::vector<double>> scores; // per level, as each was reached
    std::map<std::string, const ShapeResult *> byKey;
    ASSERT_TRUE(search.run([&](const ShapeSearchEvent &e) {
        if (e.shape)
            scores[e.shape->key].push_back(e.shape->score);
        return true;
    }));
    for (const ShapeResult &r : search.shapes())
        byKey[r.key] = &r;
    for (std::size_t level = 0; level + 1 < search.levels().size(); ++level) {
        std::vector<std::string> reached;
        for (const auto &[key, each] : scores)
            if (each.size() > level)
                reached.push_back(key);
        std::sort(reached.begin(), reached.end(), [&](const std::string &a, const std::string &b) {
            const double sa = scores[a][level], sb = scores[b][level];
            if (sa != sb)
                return sa > sb;
            const int ma = byKey[a]->organism.moduleCount(), mb = byKey[b]->organism.moduleCount();
            return ma != mb ? ma < mb : byKey[a]->order < byKey[b]->order;
        });
        ASSERT_GE(reached.size(), 2u) << "level " << level;
        for (std::size_t r = 0; r < reached.size(); ++r) {
            const bool better = r < reached.size() / 2 && !byKey[reached[r]]->dropped;
            EXPECT_EQ(scores[reached[r]].size() > level + 1, better)
                << "level " << level << " rank " << r << " of " << reached.size();
        }
    }
    EXPECT_GT(search.promotions(), 0);
}

} // namespace
} // namespace loco
