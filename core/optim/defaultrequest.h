// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optimizationrequest.h"

#include <cstdint>
#include <string>

namespace loco {

// The request `loco optimize` makes with no method options: the default
// method with its default starts, a budget of true evaluations. Callers
// that run many searches (a gait library, a shape search) add their
// training on top.
inline OptimizationRequest defaultMethodRequest(CpgKind kind, Task task, const FitnessWeights &weights,
                                                const SimConfig &sim, double seconds, std::uint64_t seed,
                                                long long evaluations)
{
    OptimizationRequest r;
    r.kind = kind;
    r.method = std::string(kDefaultMethod);
    r.structuredStarts = r.method == "cmaes" && kDefaultStructuredStarts;
    r.task = task;
    r.weights = weights;
    r.sim = sim;
    r.seconds = seconds;
    r.iterations = 0;
    r.evaluations = evaluations;
    r.seed = seed;
    return r;
}

} // namespace loco
