// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "fitness/evaluation.h"
#include "fitness/task.h"
#include "optim/failuretraining.h"
#include "optim/optimizationrun.h"
#include "optim/optimizerfactory.h"
#include "optim/requesterror.h"
#include "result.h"
#include "sim/failurescenario.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// One optimization, whoever asks for it (the CLI, the studio, a study): the
// CPG, the method and its settings, the task and fitness weights, the
// physics, failure training, the budget, the seed and the threads. Checked
// once, in fromJson; its JSON form is what projects, checkpoints and run
// files record. The organism is given when the problem is built.
struct OptimizationRequest
{
    Q_DECLARE_TR_FUNCTIONS(OptimizationRequest)

public:
    CpgKind kind = CpgKind::Sine;
    std::string method = std::string(kDefaultMethod); // one of kMethods
    Task task = Task::Forward;
    FitnessWeights weights;                  // Eq. 4.1's a and b
    SimConfig sim;                           // the physics every evaluation runs with
    int iterations = 30;                     // budget; 0: no limit (then evaluations or minutes)
    long long evaluations = 0;               // budget in true evaluations; 0: no limit
    double minutes = 0;                      // budget in wall-clock minutes; 0: no limit
    double seconds = 10.0;                   // simulated seconds per evaluation
    std::uint64_t seed = 1;
    int threads = 0;                         // 0: one per core
    std::optional<double> rMin;              // fe-pso, fe-ga: default thesis Table 4.1
    std::optional<double> trueEvaluationFloor; // P'_E of fe-pso, fe-ga: default 0.6
    std::optional<double> vmax;              // pso, fe-pso: default 0.2
    MethodCoefficients coefficients;         // population size, c1, c2, w, mutation, keep, σ0
    // cmaes: start from the best structured gait ("starts"). False here so a
    // request stays valid for any method; the CLI and the studio apply
    // kDefaultStructuredStarts when the user does not choose.
    bool structuredStarts = false;
    // sine: modules mirrored across the long axis share f and A ("sharing": "mirror").
    bool mirrorSharing = false;
    std::string failures = "none";           // "none", "all:K", "random:K:N", "worst:K:N"
    FailureTraining::Aggregate aggregate = FailureTraining::Aggregate::Sum;
    // Explicit training scenarios (the studio's "Train for these failures",
    // the CLI's scenarios:FILE): when set, `failures` is ignored.
    std::optional<std::vector<FailureScenario>> scenarios;
    std::string scenarioSource = "studio";   // where `scenarios` came from, for results
    // Train across physics (docs/physics-ranges.md): k physics drawn from
    // these ranges around `sim` with `seed`, every candidate run under each.
    std::optional<PhysicsRanges> simRanges;

    RunBudget budget() const;
    MethodOptions methodOptions() const;
    EvaluationSettings evaluationSettings() const;
    // The training for an organism of `moduleCount` modules, or the error.
    // scenarios:FILE reads the file each time: callers keep the result.
    Result<FailureTraining, RequestError> training(int moduleCount) const;
    // The problem for `organism`, or the error (the request's own checks
    // again, and what depends on the organism: failure modules).
    Result<LocomotionProblem, RequestError> problem(const Organism &organism) const;
    // "pso sine": how runs and gaits made with this request are named.
    QString shortName() const;

    // The request's own checks (everything but the organism).
    Result<void, RequestError> validate() const;

    QJsonObject toJson() const;
    // Missing keys keep their defaults; a malformed or out-of-range value is
    // an error naming its key. "sim" holds SimConfig keys as gaits record
    // them, "weights" is {"a": A, "b": B}.
    static Result<OptimizationRequest, RequestError> fromJson(const QJsonObject &object);
    // The request a checkpoint continues: what it optimized (CPG, task,
    // weights, physics, training, method, seed) from the checkpoint, the
    // budget and threads from `base`. A scenario or setting the checkpoint
    // holds but this version cannot read is an error, not dropped.
    static Result<OptimizationRequest, RequestError> fromCheckpoint(const QJsonObject &checkpoint,
                                                                    const OptimizationRequest &base);

    bool operator==(const OptimizationRequest &) const = default;
};

} // namespace loco
