// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "fitness/task.h"
#include "sim/simulator.h"

#include <span>

namespace loco {

// What a gait is scored for: the task, its weights and how long it runs.
struct EvaluationSettings
{
    Task task = Task::Forward;
    FitnessWeights weights;
    double duration = 10.0;
};

struct Evaluation
{
    double fitness = 0;   // kUnstableFitness when the guard stopped the run
    Motion motion;
    SimResult sim;
};

// Simulates one CPG parameter vector on a simulator and scores it.
// A parameter vector that does not fit (wrong size, non-finite) breaks its
// contract (contract.h): makeCpg and gait files check them first.
Evaluation evaluate(const Simulator &simulator, CpgKind kind, std::span<const double> parameters,
                    const EvaluationSettings &settings, const SimOptions &options = {});

} // namespace loco
