// SPDX-License-Identifier: GPL-3.0-or-later
#include "rangespread.h"

#include "contract.h"
#include "evaluator.h"
#include "sim/simulator.h"

#include <algorithm>

namespace loco {

RangeSpread measureRangeSpread(const Organism &organism, CpgKind kind, std::span<const double> parameters,
                               const EvaluationSettings &settings, const std::vector<SimConfig> &physics,
                               const FailureScenario &failures, Evaluator &evaluator)
{
    if (physics.empty())
        contractViolation("a spread over no physics");
    RangeSpread spread;
    spread.each.resize(physics.size());
    evaluator.run(physics.size(), [&](std::size_t i) {
        const Simulator simulator(organism, physics[i], failures);
        spread.each[i] = evaluate(simulator, kind, parameters, settings);
    });
    const double direction = settings.task == Task::Backward ? -1.0 : 1.0;
    const auto along = [&](const Evaluation &e) { return direction * e.motion.dx; };
    const auto byDistance = std::minmax_element(spread.each.begin(), spread.each.end(),
                                                [&](const Evaluation &a, const Evaluation &b) { return along(a) < along(b); });
    const auto byFitness = std::minmax_element(spread.each.begin(), spread.each.end(),
                                               [](const Evaluation &a, const Evaluation &b) { return a.fitness < b.fitness; });
    spread.worstDx = byDistance.first->motion.dx;
    spread.bestDx = byDistance.second->motion.dx;
    spread.worstFitness = byFitness.first->fitness;
    spread.bestFitness = byFitness.second->fitness;
    for (const Evaluation &e : spread.each) {
        spread.meanDx += e.motion.dx;
        spread.meanFitness += e.fitness;
        spread.unstable += e.sim.unstable ? 1 : 0;
    }
    spread.meanDx /= double(spread.each.size());
    spread.meanFitness /= double(spread.each.size());
    return spread;
}

} // namespace loco
