// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "fitness/evaluation.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"

#include <span>
#include <vector>

namespace loco {

class Evaluator;

// How one gait fares over a set of physics (the k drawn from a ranges
// file): what `loco simulate --physics-ranges` prints and the Gaits table
// shows. "Worst" and "best" are by distance along the task's direction
// (backward counts −Δx), and by fitness.
struct RangeSpread
{
    std::vector<Evaluation> each;     // one per physics, in the given order
    double meanDx = 0, worstDx = 0, bestDx = 0;
    double meanFitness = 0, worstFitness = 0, bestFitness = 0;
    int unstable = 0;                 // evaluations the plausibility guard stopped
};

// Simulates the gait once under every physics, spread over the evaluator's
// threads (values do not depend on their count). `physics` must not be empty.
RangeSpread measureRangeSpread(const Organism &organism, CpgKind kind, std::span<const double> parameters,
                               const EvaluationSettings &settings, const std::vector<SimConfig> &physics,
                               const FailureScenario &failures, Evaluator &evaluator);

} // namespace loco
