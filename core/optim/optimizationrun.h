// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "evaluator.h"
#include "locomotionproblem.h"
#include "optimizer.h"
#include "optimizerfactory.h"
#include "progressrecord.h"
#include "random.h"
#include "result.h"

#include <QJsonObject>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// When a run stops: after a number of iterations, once a number of true
// evaluations has been spent, or once a wall-clock time has passed (the
// iteration that crosses a limit completes). A wall-clock budget depends on
// the machine: the run's history records the iterations it reached, which
// give the same result again as an iteration budget.
struct RunBudget
{
    int iterations = 0;            // 0: no limit
    long long evaluations = 0;     // 0: no limit
    double wallSeconds = 0;        // 0: no limit
    bool reached(int iteration, long long evaluations, double elapsedSeconds) const;
};

// One optimization of a LocomotionProblem: drives an ask/tell optimizer,
// picks the failure scenarios of each iteration, counts true evaluations,
// keeps the history, and checkpoints its whole state.
class OptimizationRun final
{
public:
    OptimizationRun(LocomotionProblem problem, std::string method, std::uint64_t seed, MethodOptions options = {});

    // One iteration: ask, simulate every candidate under this iteration's
    // scenarios, tell. Returns the iteration's progress record.
    ProgressRecord step(Evaluator &evaluator);

    // Iterates until the budget is reached or `progress` returns false.
    // Returns true when the budget was reached.
    bool run(Evaluator &evaluator, const RunBudget &budget, const std::function<bool(const ProgressRecord &)> &progress);

    const LocomotionProblem &problem() const { return m_problem; }
    const Optimizer &optimizer() const { return *m_optimizer; }
    const std::string &method() const { return m_method; }
    std::uint64_t seed() const { return m_seed; }
    int iteration() const { return static_cast<int>(m_history.size()); }
    long long trueEvaluations() const { return m_trueEvaluations; }
    const std::vector<ProgressRecord> &history() const { return m_history; }
    std::string settingsText() const;  // method, optimizer and training settings, for results
    // Simulations (true evaluations) one candidate costs in an iteration:
    // the number of failure scenarios it is scored under, times the drawn
    // physics when it trains across ranges.
    std::size_t simulationsPerCandidate() const;

    // The whole state, including the problem's identity.
    QJsonObject checkpoint() const;
    // Continues from a checkpoint of the same problem; an error of no file
    // (the caller names it), and this run unchanged, for a corrupt one or one
    // of another problem.
    Result<void> restore(const QJsonObject &checkpoint);

    // The problem's identity as written in checkpoints.
    static QJsonObject problemIdentity(const LocomotionProblem &problem);

private:
    std::vector<FailureScenario> scenariosForThisIteration();
    std::string rangesText() const; // " sim_ranges=K:AGGREGATE", or nothing without ranges
    void rerankWorstScenarios(Evaluator &evaluator);

    LocomotionProblem m_problem;
    std::string m_method;
    std::uint64_t m_seed;
    MethodOptions m_options;
    std::unique_ptr<Optimizer> m_optimizer;
    Random m_random;                          // scenario draws (random, worst)
    std::vector<FailureScenario> m_combinations; // all:K / the pool for random and worst
    std::vector<FailureScenario> m_worst;     // worst: the scenarios trained on now
    long long m_trueEvaluations = 0;
    double m_elapsedBefore = 0;               // seconds spent before a resume
    std::vector<ProgressRecord> m_history;
};

// Checkpoint files: written atomically; read with readBoundedFile
// (files::kCheckpoint). Errors name the file.
Result<void> saveCheckpointFile(const QJsonObject &checkpoint, const std::string &path);
Result<QJsonObject> loadCheckpointFile(const std::string &path);

} // namespace loco
