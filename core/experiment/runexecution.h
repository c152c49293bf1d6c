// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/evaluator.h"
#include "optim/locomotionproblem.h"
#include "optim/optimizationrequest.h"
#include "optim/optimizerfactory.h"
#include "result.h"
#include "runresult.h"
#include "study.h"

#include <functional>
#include <optional>
#include <string>

namespace loco {

// A run's request: the spec's physics, weights and budget with the run's
// CPG, method, seed and swept settings. `loco optimize` builds the same
// request from the same options, so both give bit-identical results.
OptimizationRequest runRequest(const Study &study, const PlannedRun &run);

// The run's problem and method options, from its request.
struct RunSetup
{
    LocomotionProblem problem;
    MethodOptions options;
};

// The error names the run ("RUN-ID: ..."); Study::load refuses a study
// with a run that has none, so this fails only for a study made otherwise.
Result<RunSetup> runSetup(const Study &study, const PlannedRun &run);

// Runs one planned run to its budget and renders its files: the result, or
// nullopt when `cancelled` said stop between two iterations (the run is
// abandoned), or the error of a run that failed.
Result<std::optional<RunResult>> executeRun(const Study &study, const PlannedRun &run, Evaluator &evaluator,
                                            const std::function<bool()> &cancelled);

} // namespace loco
