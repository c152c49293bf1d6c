// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "evaluator.h"
#include "gait/gait.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"

#include <functional>
#include <optional>
#include <vector>

namespace loco {

// Called after each batch with the simulations done so far and in all;
// returning false stops the computation.
using FailureMatrixProgress = std::function<bool(int done, int total)>;

// One gait's fitness under each of `scenarios` (e.g. stuckCombinations(m, K),
// healthy first), scored as the gait records it (task, weights, physics)
// over `seconds` of gait. The simulations run on the evaluator's threads;
// with `progress` they run in batches of one scenario per thread, so a stop
// waits for at most one simulation per thread. The values do not depend on
// the batching. nullopt when `progress` stopped it.
std::optional<std::vector<double>> fitnessUnderFailures(const Organism &organism, const Gait &gait, double seconds,
                                                        const std::vector<FailureScenario> &scenarios,
                                                        Evaluator &evaluator,
                                                        const FailureMatrixProgress &progress = {});

} // namespace loco
