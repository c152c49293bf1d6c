// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapesearch.h"

#include "contract.h"
#include "optim/bestgait.h"
#include "optim/defaultrequest.h"
#include "optim/failuretraining.h"
#include "optim/gaitlibrarybuilder.h"
#include "optim/optimizationrequest.h"
#include "optim/optimizationrun.h"
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"
#include "shapesearchjson.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

namespace loco {

namespace {

// Exhaustive when every distinct robot fits this many generations.
constexpr int kExhaustiveGenerations = 4;
// Tournament size for parents: mild pressure, so weaker families still breed.
constexpr int kTournament = 3;
// Unpromoted shapes per level whose checkpoints are kept: the nearest to the
// promotion line. Any other shape promoted later starts its gait search again
// from its seed, which gives the same gait (docs/shapes.md), only
// slower; so the state stays bounded without changing a result.
constexpr int kKeptPerLevelFactor = 2;

int firstModules(const ShapeSearchSettings &s)
{
    return s.minModules > 0 ? s.minModules : s.modules;
}

ShapeConstraints constraintsOf(const ShapeSearchSettings &s)
{
    return ShapeConstraints{firstModules(s), s.modules, s.orientations};
}

// The request `loco optimize` would make for one shape's gait search.
OptimizationRequest requestFor(const ShapeSearchSettings &s, std::uint64_t seed, long long budget)
{
    OptimizationRequest r = defaultMethodRequest(s.kind, s.task, s.weights, s.sim, s.seconds, seed, budget);
    r.failures = s.failures == "single" ? "all:1" : "none";
    r.aggregate = s.failures == "single" && s.worstFailure ? FailureTraining::Aggregate::Min
                                                           : FailureTraining::Aggregate::Mean;
    return r;
}

// From the search seed and the key alone: the order shapes are scored in,
// and a resume, leave every shape's gait as it is.
std::uint64_t shapeSeed(std::uint64_t searchSeed, const std::string &key)
{
    return scenarioSeed(searchSeed, "shape\n" + key);
}

// How far the healthy robot got along its task, in module lengths (the
// rotate tasks have no line to measure along: their fitness stands in).
double progressOf(Task task, const Evaluation &e, double moduleSize)
{
    switch (task) {
    case Task::Forward:
        return e.motion.dx / moduleSize;
    case Task::Backward:
        return -e.motion.dx / moduleSize;
    default:
        return e.fitness;
    }
}

std::vector<Evaluation> evaluateUnder(const Organism &organism, const Gait &gait, double seconds,
                                      const std::vector<FailureScenario> &scenarios, Evaluator &evaluator)
{
    std::vector<Simulator> simulators;
    simulators.reserve(scenarios.size());
    for (const FailureScenario &s : scenarios)
        simulators.emplace_back(organism, gait.config, s);
    std::vector<Evaluation> out(scenarios.size());
    const EvaluationSettings settings{gait.task, gait.weights, seconds};
    evaluator.run(scenarios.size(), [&](std::size_t i) {
        out[i] = evaluate(simulators[i], gait.kind, gait.parameters, settings);
        out[i].sim = {}; // the trajectory is not needed, only the motion
    });
    return out;
}

// What a mutation did, read from parent and child (mutateAny does not say).
std::string mutationName(const Organism &parent, const Organism &child)
{
    if (child.moduleCount() > parent.moduleCount())
        return "add";
    if (child.moduleCount() < parent.moduleCount())
        return "remove";
    auto orientations = [](const Organism &o) {
        std::string chars;
        for (const Module &m : o.modules())
            chars += orientationChar(m.orientation);
        std::sort(chars.begin(), chars.end());
        return chars;
    };
    return orientations(parent) == orientations(child) ? "move" : "turn";
}

bool lessOrder(const ShapeResult &a, double scoreA, const ShapeResult &b, double scoreB)
{
    if (scoreA != scoreB)
        return scoreA > scoreB;
    if (a.organism.moduleCount() != b.organism.moduleCount())
        return a.organism.moduleCount() < b.organism.moduleCount();
    return a.order < b.order;
}

bool decideExhaustive(const ShapeSearchSettings &s)
{
    const long long limit = static_cast<long long>(kExhaustiveGenerations) * s.population;
    const ShapeSymmetry symmetry = symmetryFor(s.task);
    const double groupSize = static_cast<double>(symmetriesOf(symmetry).size());
    long long total = 0;
    for (int n = firstModules(s); n <= s.modules; ++n) {
        // At most groupSize placements give one robot: a cheap lower bound
        // keeps large spaces from being enumerated just to be refused.
        if (n > 8 || std::pow(double(s.orientations.count()), n) / groupSize > double(limit - total))
            return false;
        total += countShapes(n, s.orientations, symmetry).robots;
        if (total > limit)
            return false;
    }
    return true;
}

} // namespace

Result<void> checkShapeSearchSettings(const ShapeSearchSettings &s)
{
    auto bad = [](const char *option, const std::string &message) { return Error{option, 0, 0, message}; };
    if (s.modules < 1 || s.modules > grid::kMaxModules)
        return bad("--modules", "must be 1.." + std::to_string(grid::kMaxModules));
    if (s.minModules < 0 || s.minModules > s.modules)
        return bad("--min-modules", "must be 1..--modules (" + std::to_string(s.modules) + ")");
    if (s.orientations.count() == 0)
        return bad("--orientations", "needs at least one orientation");
    if (s.firstBudget < 1 || s.firstBudget > 1000000000)
        return bad("--first-budget", "must be a whole number 1..1000000000");
    if (s.finalBudget < s.firstBudget || s.finalBudget > 1000000000)
        return bad("--final-budget", "must be a whole number from --first-budget (" + std::to_string(s.firstBudget)
                                         + ") to 1000000000");
    if (!(s.dropBelow >= 0) || !std::isfinite(s.dropBelow))
        return bad("--drop-below", "must be a number >= 0");
    if (s.population < 1 || s.population > 10000)
        return bad("--population", "must be a whole number 1..10000");
    if (s.totalEvaluations < 0)
        return bad("--evaluations", "must be a whole number >= 0");
    if (!(s.minutes >= 0) || !std::isfinite(s.minutes))
        return bad("--minutes", "must be a number >= 0");
    if (s.failures != "none" && s.failures != "single")
        return bad("--failures", "must be none or single, not '" + s.failures + "'");
    if (!(s.failureWeight >= 0 && s.failureWeight <= 1))
        return bad("--failure-weight", "must be a number 0..1");
    if (!(s.modulePenalty >= 0) || !std::isfinite(s.modulePenalty))
        return bad("--module-penalty", "must be a number >= 0");
    if (s.start) {
        const int m = s.start->moduleCount();
        if (m < firstModules(s) || m > s.modules)
            return bad("--start", "has " + std::to_string(m) + " modules; candidates have "
                                      + std::to_string(firstModules(s)) + ".." + std::to_string(s.modules));
        for (const Module &module : s.start->modules())
            if (!s.orientations.allows(module.orientation))
                return bad("--start", "module " + std::to_string(module.id) + "'s orientation '"
                                          + std::string(1, orientationChar(module.orientation))
                                          + "' is not among --orientations (" + s.orientations.text() + ")");
    }
    const OptimizationRequest r = requestFor(s, s.seed, s.firstBudget);
    if (auto valid = r.validate(); !valid)
        return Error{"--" + valid.error().key, 0, 0, valid.error().message.toStdString()};
    return success();
}

ShapeSearch::ShapeSearch(ShapeSearchSettings settings, Evaluator &evaluator)
    : m_settings(std::move(settings)), m_evaluator(evaluator), m_random(m_settings.seed)
{
    for (long long b = m_settings.firstBudget; b < m_settings.finalBudget; b *= 2)
        m_levels.push_back(b);
    m_levels.push_back(m_settings.finalBudget);
    m_exhaustive = decideExhaustive(m_settings);
}

long long ShapeSearch::evaluationsDone() const
{
    long long total = 0;
    for (const ShapeResult &s : m_shapes)
        total += s.evaluations;
    return total;
}

bool ShapeSearch::seen(const std::string &key) const
{
    for (const ShapeResult &s : m_shapes)
        if (s.key == key)
            return true;
    for (const Candidate &c : m_pending)
        if (c.key == key)
            return true;
    return false;
}

bool ShapeSearch::limitReached(double elapsedSeconds) const
{
    return (m_settings.totalEvaluations > 0 && evaluationsDone() >= m_settings.totalEvaluations)
           || (m_settings.minutes > 0 && elapsedSeconds >= m_settings.minutes * 60.0);
}

std::vector<const ShapeResult *> ShapeSearch::ranking() const
{
    std::vector<const ShapeResult *> out;
    for (const ShapeResult &s : m_shapes)
        out.push_back(&s);
    std::sort(out.begin(), out.end(), [](const ShapeResult *a, const ShapeResult *b) {
        if (a->dropped != b->dropped)
            return !a->dropped; // a shape that does not move ranks after every shape that does
        return lessOrder(*a, a->score, *b, b->score);
    });
    return out;
}

void ShapeSearch::score(ShapeResult &shape, const Gait &gait) const
{
    const bool single = m_settings.failures == "single";
    const std::vector<FailureScenario> scenarios =
        single ? stuckCombinations(shape.organism.moduleCount(), 1) : std::vector<FailureScenario>{FailureScenario()};
    const std::vector<Evaluation> e = evaluateUnder(shape.organism, gait, m_settings.seconds, scenarios, m_evaluator);
    shape.healthyFitness = e.front().fitness;
    shape.healthyDx = e.front().motion.dx;
    shape.score = shape.healthyFitness;
    shape.worstFailureDx.reset();
    shape.worstFailure.clear();
    if (single && e.size() > 1) {
        std::size_t worst = 1;
        double sum = 0;
        for (std::size_t i = 1; i < e.size(); ++i) {
            sum += e[i].fitness;
            if (e[i].fitness < e[worst].fitness)
                worst = i;
        }
        const double failed = m_settings.worstFailure ? e[worst].fitness : sum / double(e.size() - 1);
        shape.score = (1 - m_settings.failureWeight) * shape.healthyFitness + m_settings.failureWeight * failed;
        shape.worstFailureDx = e[worst].motion.dx;
        shape.worstFailure = scenarios[worst].toString();
    }
    shape.score -= m_settings.modulePenalty * shape.organism.moduleCount();
    if (shape.budget == m_levels.front())
        shape.dropped = progressOf(m_settings.task, e.front(), m_settings.sim.moduleSize) < m_settings.dropBelow;
}

std::optional<ShapeResult> ShapeSearch::scoreAtLevel(const ShapeResult &base, int level, bool promoted,
                                                     const std::function<bool(const ShapeSearchEvent &)> &progress)
{
    const OptimizationRequest request =
        requestFor(m_settings, shapeSeed(m_settings.seed, base.key), m_levels[static_cast<std::size_t>(level)]);
    auto problem = request.problem(base.organism);
    if (!problem)
        contractViolation("a shape's request is invalid (checkShapeSearchSettings not called?): "
                          + problem.error().text().toStdString());
    const LocomotionProblem fresh = *problem;
    std::optional<OptimizationRun> run;
    run.emplace(std::move(*problem), request.method, request.seed, request.methodOptions());
    // Without its checkpoint (not kept, see kKeptPerLevelFactor) the search
    // starts again from its seed and reaches the same gait.
    if (!base.checkpoint.isEmpty() && !run->restore(base.checkpoint))
        run.emplace(fresh, request.method, request.seed, request.methodOptions());
    const long long others = evaluationsDone() - (promoted ? base.evaluations : 0);
    const int scored = static_cast<int>(m_shapes.size());
    const bool done = run->run(m_evaluator, request.budget(), [&](const ProgressRecord &record) {
        return !progress || progress(ShapeSearchEvent{nullptr, promoted, others + record.trueEvaluations,
                                                      m_settings.totalEvaluations, scored});
    });
    if (!done)
        return std::nullopt;
    ShapeResult out = base;
    out.gait = bestGait(*run);
    out.evaluations = run->trueEvaluations();
    out.budget = request.evaluations;
    out.checkpoint = run->checkpoint();
    score(out, out.gait);
    return out;
}

std::optional<ShapeSearch::Promotion> ShapeSearch::nextPromotion() const
{
    for (int level = 0; level + 1 < static_cast<int>(m_levels.size()); ++level) {
        std::vector<std::size_t> reached;
        for (std::size_t i = 0; i < m_shapes.size(); ++i)
            if (levelOf(m_shapes[i]) >= level)
                reached.push_back(i);
        std::sort(reached.begin(), reached.end(), [&](std::size_t a, std::size_t b) {
            const auto l = static_cast<std::size_t>(level);
            return lessOrder(m_shapes[a], m_levelScores[a][l], m_shapes[b], m_levelScores[b][l]);
        });
        // The better half of the shapes that reached this budget (dropped
        // ones count: they took part and lost) go on, once each.
        for (std::size_t r = 0; r < reached.size() / 2; ++r) {
            const ShapeResult &s = m_shapes[reached[r]];
            if (!s.dropped && levelOf(s) == level)
                return Promotion{reached[r], level};
        }
    }
    return std::nullopt;
}

void ShapeSearch::keepCheckpointsBounded()
{
    const int last = static_cast<int>(m_levels.size()) - 1;
    const std::size_t keep = static_cast<std::size_t>(kKeptPerLevelFactor * m_settings.population);
    for (int level = 0; level <= last; ++level) {
        std::vector<std::size_t> waiting;
        for (std::size_t i = 0; i < m_shapes.size(); ++i)
            if (levelOf(m_shapes[i]) == level)
                waiting.push_back(i);
        std::sort(waiting.begin(), waiting.end(), [&](std::size_t a, std::size_t b) {
            const auto l = static_cast<std::size_t>(level);
            return lessOrder(m_shapes[a], m_levelScores[a][l], m_shapes[b], m_levelScores[b][l]);
        });
        std::size_t kept = 0;
        for (const std::size_t i : waiting) {
            ShapeResult &s = m_shapes[i];
            const bool promotable = level < last && !s.dropped && kept < keep;
            if (promotable)
                ++kept;
            else
                s.checkpoint = QJsonObject();
        }
    }
}

std::vector<ShapeSearch::Candidate> ShapeSearch::enumeratedCandidates() const
{
    const ShapeSymmetry symmetry = symmetryFor(m_settings.task);
    std::vector<Organism> all;
    for (int n = firstModules(m_settings); n <= m_settings.modules; ++n)
        forEachShape(n, m_settings.orientations, symmetry, [&](const Organism &o) {
            all.push_back(o);
            return true;
        });
    // A shuffle of its own seed: key order would score one family after
    // another, and a stop part-way would have seen only the first.
    Random shuffle(scenarioSeed(m_settings.seed, "enumeration"));
    for (std::size_t i = all.size(); i > 1; --i)
        std::swap(all[i - 1], all[static_cast<std::size_t>(shuffle.index(static_cast<int>(i)))]);
    std::vector<Candidate> out;
    if (m_settings.start) {
        const Organism start = canonicalShape(*m_settings.start, symmetry);
        out.push_back(Candidate{start, shapeKey(start, symmetry), "start"});
    }
    for (Organism &o : all) {
        std::string key = shapeKey(o, symmetry);
        if (out.empty() || out.front().key != key)
            out.push_back(Candidate{std::move(o), std::move(key), "enumerated"});
    }
    return out;
}

std::vector<ShapeSearch::Candidate> ShapeSearch::nextGeneration()
{
    const int population = m_settings.population;
    std::vector<Candidate> out;
    auto taken = [&](const std::string &key) {
        return seen(key) || std::any_of(out.begin(), out.end(), [&](const Candidate &c) { return c.key == key; });
    };
    if (m_exhaustive) {
        for (Candidate &c : enumeratedCandidates()) {
            if (static_cast<int>(out.size()) >= population)
                break;
            if (!taken(c.key))
                out.push_back(std::move(c));
        }
        if (!out.empty())
            ++m_generation;
        return out;
    }

    const ShapeSymmetry symmetry = symmetryFor(m_settings.task);
    const ShapeConstraints constraints = constraintsOf(m_settings);
    // Diversity: one footprint (an L, a line) gives at most this many of a
    // generation's children, so one family does not take over.
    const int perFootprint = std::max(2, (population + 3) / 4);
    std::map<std::string, int> footprints;
    auto offer = [&](const Organism &organism, std::string origin) {
        Organism shape = canonicalShape(organism, symmetry);
        std::string key = shapeKey(shape, symmetry);
        if (taken(key))
            return;
        int &count = footprints[footprintKey(shape)];
        if (count >= perFootprint)
            return;
        ++count;
        out.push_back(Candidate{std::move(shape), std::move(key), std::move(origin)});
    };
    if (m_generation == 0 && m_settings.start)
        offer(*m_settings.start, "start");
    std::vector<std::size_t> parents;
    for (std::size_t i = 0; i < m_shapes.size(); ++i)
        if (!m_shapes[i].dropped)
            parents.push_back(i);
    // Bounded: a small space runs out of new shapes; then the generation is
    // smaller, and an empty one ends the search.
    const int attempts = 20 * population;
    for (int a = 0; a < attempts && static_cast<int>(out.size()) < population; ++a) {
        if (parents.empty() || a >= attempts / 2) {
            const int span = m_settings.modules - constraints.minModules + 1;
            offer(randomShape(constraints.minModules + m_random.index(span), constraints, m_random), "random");
            continue;
        }
        std::size_t best = parents[static_cast<std::size_t>(m_random.index(static_cast<int>(parents.size())))];
        for (int t = 1; t < kTournament; ++t) {
            const std::size_t other =
                parents[static_cast<std::size_t>(m_random.index(static_cast<int>(parents.size())))];
            if (lessOrder(m_shapes[other], m_shapes[other].score, m_shapes[best], m_shapes[best].score))
                best = other;
        }
        const Organism &parent = m_shapes[best].organism;
        const Organism child = mutateAny(parent, constraints, m_random);
        offer(child, mutationName(parent, child) + " of " + parent.name());
    }
    if (!out.empty()) // an empty generation is none: the search ends
        ++m_generation;
    return out;
}

bool ShapeSearch::run(const std::function<bool(const ShapeSearchEvent &)> &progress)
{
    auto started = std::chrono::steady_clock::now();
    // Keeps m_elapsedBefore current, so a state() taken in `progress` (or
    // after a stop) holds the time spent.
    auto account = [&] {
        const auto now = std::chrono::steady_clock::now();
        m_elapsedBefore += std::chrono::duration<double>(now - started).count();
        started = now;
    };
    auto report = [&](std::size_t index, bool promoted) {
        account();
        return !progress || progress(ShapeSearchEvent{&m_shapes[index], promoted, evaluationsDone(),
                                                      m_settings.totalEvaluations, static_cast<int>(m_shapes.size())});
    };
    for (;;) {
        account();
        if (limitReached(m_elapsedBefore))
            return true;
        if (!m_pending.empty()) {
            const Candidate &c = m_pending.front();
            ShapeResult base;
            base.key = c.key;
            base.order = static_cast<int>(m_shapes.size()) + 1;
            base.organism = c.organism;
            base.organism.setName("shape-" + std::to_string(base.order));
            // A child is not its parent: the start's "five modules in a row"
            // would otherwise follow every shape grown from it into its file.
            if (c.origin != "start")
                base.organism.setDescription("Shape search, generation " + std::to_string(m_generation) + ": " +
                                             c.origin + ".");
            base.generation = m_generation;
            base.origin = c.origin;
            auto scored = scoreAtLevel(base, 0, false, progress);
            if (!scored) {
                account();
                return false;
            }
            m_shapes.push_back(std::move(*scored));
            m_levelScores.push_back({m_shapes.back().score});
            m_pending.erase(m_pending.begin());
            keepCheckpointsBounded();
            if (!report(m_shapes.size() - 1, false))
                return false;
            continue;
        }
        if (const auto promotion = nextPromotion()) {
            auto scored = scoreAtLevel(m_shapes[promotion->shape], promotion->level + 1, true, progress);
            if (!scored) {
                account();
                return false;
            }
            m_shapes[promotion->shape] = std::move(*scored);
            m_levelScores[promotion->shape].push_back(m_shapes[promotion->shape].score);
            ++m_promotions;
            keepCheckpointsBounded();
            if (!report(promotion->shape, true))
                return false;
            continue;
        }
        m_pending = nextGeneration();
        if (m_pending.empty())
            return true; // nothing new to score and nothing to promote
    }
}

QJsonObject ShapeSearch::state() const
{
    QJsonArray shapes;
    for (std::size_t i = 0; i < m_shapes.size(); ++i)
        shapes.append(shapeResultToJson(m_shapes[i], m_levelScores[i]));
    QJsonArray pending;
    for (const Candidate &c : m_pending)
        pending.append(QJsonObject{{QStringLiteral("grid"), QString::fromStdString(writeGrid(c.organism))},
                                   {QStringLiteral("key"), QString::fromStdString(c.key)},
                                   {QStringLiteral("origin"), QString::fromStdString(c.origin)}});
    return QJsonObject{
        {QStringLiteral("format"), QLatin1String(kShapeSearchFormat)},
        {QStringLiteral("version"), kShapeSearchVersion},
        {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        {QStringLiteral("settings"), shapeSearchSettingsToJson(m_settings)},
        {QStringLiteral("limits"), shapeSearchLimitsToJson(m_settings)},
        {QStringLiteral("plan"), planToJson()},
        {QStringLiteral("random"), QString::fromStdString(m_random.state())},
        {QStringLiteral("elapsed_seconds"), m_elapsedBefore},
        {QStringLiteral("shapes"), shapes},
        {QStringLiteral("pending"), pending},
    };
}

QJsonObject ShapeSearch::planToJson() const
{
    return QJsonObject{
        {QStringLiteral("candidates"), m_exhaustive ? QStringLiteral("exhaustive") : QStringLiteral("evolutionary")},
        {QStringLiteral("generations"), m_generation},
        {QStringLiteral("shapes_scored"), static_cast<int>(m_shapes.size())},
        {QStringLiteral("promotions"), m_promotions},
        {QStringLiteral("evaluations"), QString::number(evaluationsDone())},
        {QStringLiteral("levels"), [&] {
             QJsonArray levels;
             for (const long long b : m_levels)
                 levels.append(QString::number(b));
             return levels;
         }()},
    };
}

Result<void> ShapeSearch::restore(const QJsonObject &state)
{
    auto corrupt = [](const std::string &why) { return plainError("corrupt shape search state: " + why); };
    if (state.value(QStringLiteral("format")).toString() != QLatin1String(kShapeSearchFormat))
        return plainError("not a LocoStudio shape search state");
    if (state.value(QStringLiteral("version")).toInt() != kShapeSearchVersion)
        return plainError("unsupported shape search state version "
                          + std::to_string(state.value(QStringLiteral("version")).toInt()));
    const QJsonObject mine = shapeSearchSettingsToJson(m_settings);
    const QJsonObject theirs = state.value(QStringLiteral("settings")).toObject();
    if (mine != theirs) {
        for (auto it = mine.begin(); it != mine.end(); ++it)
            if (theirs.value(it.key()) != it.value())
                return plainError("the search was made with other settings: its " + it.key().toStdString() + " is "
                                  + jsonText(theirs.value(it.key())) + ", now " + jsonText(it.value()));
        return plainError("the search was made with other settings");
    }
    Random random;
    if (!random.setState(state.value(QStringLiteral("random")).toString().toStdString()))
        return corrupt("bad \"random\"");
    const QJsonObject plan = state.value(QStringLiteral("plan")).toObject();
    std::vector<ShapeResult> shapes;
    std::vector<std::vector<double>> levelScores;
    for (const QJsonValue &v : state.value(QStringLiteral("shapes")).toArray()) {
        auto shape = shapeResultFromJson(v.toObject());
        if (!shape)
            return corrupt(shape.error().message);
        if (std::find(m_levels.begin(), m_levels.end(), shape->first.budget) == m_levels.end()
            || shape->second.size() != static_cast<std::size_t>(levelOfBudget(shape->first.budget) + 1))
            return corrupt("shape " + shape->first.key + " has a budget this search has no level for");
        shapes.push_back(std::move(shape->first));
        levelScores.push_back(std::move(shape->second));
    }
    std::vector<Candidate> pending;
    for (const QJsonValue &v : state.value(QStringLiteral("pending")).toArray()) {
        const QJsonObject o = v.toObject();
        const GridParseResult parsed = parseGrid(o.value(QStringLiteral("grid")).toString().toStdString(), "pending");
        if (!parsed.ok())
            return corrupt("a pending shape's grid: " + parsed.errors.front().message);
        pending.push_back(Candidate{parsed.organism, o.value(QStringLiteral("key")).toString().toStdString(),
                                    o.value(QStringLiteral("origin")).toString().toStdString()});
    }
    m_shapes = std::move(shapes);
    m_levelScores = std::move(levelScores);
    m_pending = std::move(pending);
    m_random = random;
    m_generation = plan.value(QStringLiteral("generations")).toInt();
    m_promotions = plan.value(QStringLiteral("promotions")).toInt();
    m_elapsedBefore = state.value(QStringLiteral("elapsed_seconds")).toDouble();
    return success();
}

int ShapeSearch::levelOfBudget(long long budget) const
{
    const auto it = std::find(m_levels.begin(), m_levels.end(), budget);
    return it == m_levels.end() ? -1 : static_cast<int>(it - m_levels.begin());
}

} // namespace loco
