// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shapemutation.h"

#include "cpg/cpgkind.h"
#include "fitness/evaluation.h"
#include "fitness/task.h"
#include "gait/gait.h"
#include "optim/evaluator.h"
#include "organism/organism.h"
#include "result.h"
#include "sim/simconfig.h"

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// What a shape search looks for and may spend (docs/shapes.md). Every
// candidate gets the default gait search (what `loco optimize` uses);
// budgets are true evaluations of that search.
struct ShapeSearchSettings
{
    int modules = 5;              // N: the most modules a candidate has
    int minModules = 0;           // 0: N, every candidate has exactly N modules
    OrientationSet orientations = OrientationSet::all();
    std::optional<Organism> start; // "start from my shape": the first parent

    // Successive halving: every new shape's gait search gets firstBudget
    // true evaluations; the better half of the shapes that reached a budget
    // continue their own search (from its checkpoint) to twice it, up to
    // finalBudget. A shape whose Δx stays under dropBelow module lengths at
    // its first budget does not move and is never promoted.
    long long firstBudget = 125;
    long long finalBudget = 2000;
    double dropBelow = 0.25;
    int population = 16;          // new shapes per generation

    // When to stop: total true evaluations over all shapes (0: no limit), or
    // wall-clock minutes (0: no limit), at the end of a shape's budget. A
    // wall-clock stop depends on the machine; the result records the plan
    // it reached (generations, promotions), which gives it again.
    long long totalEvaluations = 0;
    double minutes = 0;

    // The score: Eq. 4.1 of the healthy robot, or with failures "single"
    // (1 - failureWeight) x healthy + failureWeight x the mean or the worst
    // over every single stuck-at-0 failure, each shape's gait trained on
    // that score's scenarios; minus modulePenalty per module (fewer modules
    // for the same distance).
    std::string failures = "none";  // "none" or "single"
    bool worstFailure = true;        // false: the mean over single failures
    double failureWeight = 0.5;
    double modulePenalty = 0;

    CpgKind kind = CpgKind::Sine;
    Task task = Task::Forward;
    FitnessWeights weights;
    SimConfig sim;
    double seconds = 10.0;
    std::uint64_t seed = 1;
};

// Checks settings; errors name the option (--modules, --first-budget, ...)
// as the file.
Result<void> checkShapeSearchSettings(const ShapeSearchSettings &settings);

// One scored shape.
struct ShapeResult
{
    std::string key;              // shapeKey under the task's symmetry
    Organism organism;            // its canonical placement, named "shape-K"
    int order = 0;                // K: 1 for the first shape scored
    int generation = 0;
    std::string origin;           // "random", "start", "enumerated", "add of shape-3", ...
    Gait gait;                    // the best gait found so far, its fitness the training objective
    double score = 0;             // the settings' score of that gait
    double healthyFitness = 0;    // Eq. 4.1 healthy
    double healthyDx = 0;         // m
    std::optional<double> worstFailureDx;  // m, with failures in the score
    std::string worstFailure;     // its scenario text
    long long evaluations = 0;    // true evaluations spent on this shape
    long long budget = 0;         // the budget level it has reached
    bool dropped = false;         // did not move at its first budget
    QJsonObject checkpoint;       // its gait search, to continue at a larger budget
};

// What happened: a shape scored (new, or promoted to a larger budget), or
// with shape null an iteration of the shape under way (so a caller can stop
// between iterations; that shape's work is then not kept).
struct ShapeSearchEvent
{
    const ShapeResult *shape = nullptr;
    bool promoted = false;
    long long evaluationsDone = 0; // over all shapes
    long long evaluationsTotal = 0; // 0 when only a time limit applies
    int shapesScored = 0;
};

// The search: exhaustive over every distinct robot when they fit the first
// generations, evolutionary beyond (mutations of ranked parents, at most a
// few children per footprint in a generation so one family does not take
// over). Bit-identical for a seed whatever the evaluator's threads or MPI
// ranks: shapes are scored one at a time, each gait search's batches
// spread over the evaluator.
class ShapeSearch final
{
public:
    ShapeSearch(ShapeSearchSettings settings, Evaluator &evaluator);

    // Continues a search from its state(); an error (of no file: the caller
    // names it) and this search unchanged for a state of other settings.
    Result<void> restore(const QJsonObject &state);
    // Everything needed to continue: settings' identity, shapes with their
    // checkpoints, the random state, the plan reached.
    QJsonObject state() const;

    // Runs until the budget is spent or `progress` returns false (the state
    // is then still consistent: the shape under way is not in it). True
    // when the budget was spent.
    bool run(const std::function<bool(const ShapeSearchEvent &)> &progress);

    const ShapeSearchSettings &settings() const { return m_settings; }
    const std::vector<ShapeResult> &shapes() const { return m_shapes; }
    // Best score first; ties by fewer modules, then by order.
    std::vector<const ShapeResult *> ranking() const;
    long long evaluationsDone() const;

    // The budget levels of successive halving: firstBudget, twice it, ...,
    // finalBudget.
    const std::vector<long long> &levels() const { return m_levels; }
    // Whether candidates come from the enumeration of every robot (they fit
    // the first generations) rather than from mutations.
    bool exhaustive() const { return m_exhaustive; }
    int generation() const { return m_generation; }
    int promotions() const { return m_promotions; }

private:
    struct Candidate
    {
        Organism organism; // canonical placement
        std::string key;
        std::string origin;
    };
    struct Promotion
    {
        std::size_t shape = 0;
        int level = 0;
    };

    std::optional<ShapeResult> scoreAtLevel(const ShapeResult &base, int level, bool promoted,
                                            const std::function<bool(const ShapeSearchEvent &)> &progress);
    void score(ShapeResult &shape, const Gait &gait) const;
    std::optional<Promotion> nextPromotion() const;
    std::vector<Candidate> nextGeneration();
    std::vector<Candidate> enumeratedCandidates() const;
    void keepCheckpointsBounded();
    int levelOf(const ShapeResult &shape) const { return levelOfBudget(shape.budget); }
    int levelOfBudget(long long budget) const;
    QJsonObject planToJson() const;
    bool seen(const std::string &key) const;
    bool limitReached(double elapsedSeconds) const;

    ShapeSearchSettings m_settings;
    Evaluator &m_evaluator;
    std::vector<ShapeResult> m_shapes;
    std::vector<std::vector<double>> m_levelScores; // per shape: its score at each level it reached
    std::vector<Candidate> m_pending;               // this generation's shapes not scored yet
    std::vector<long long> m_levels;
    Random m_random;
    int m_generation = 0;
    int m_promotions = 0;
    bool m_exhaustive = false;
    double m_elapsedBefore = 0;                     // seconds spent before a restore
};

} // namespace loco
