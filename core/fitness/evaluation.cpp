// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluation.h"

#include "contract.h"
#include "cpg/cpg.h"


namespace loco {

Evaluation evaluate(const Simulator &simulator, CpgKind kind, std::span<const double> parameters,
                    const EvaluationSettings &settings, const SimOptions &options)
{
    const auto cpg = makeCpg(kind, simulator.model().moduleCount(), parameters);
    if (!cpg)
        contractViolation("CPG parameters do not fit the robot");
    SimOptions runOptions = options;
    runOptions.duration = settings.duration;
    Evaluation result;
    result.sim = simulator.run(*cpg, runOptions);
    result.motion = measureMotion(result.sim.startCentres, result.sim.endCentres, result.sim.headingChange);
    result.fitness = result.sim.unstable ? kUnstableFitness
                                         : taskFitness(settings.task, result.motion, settings.weights,
                                                       simulator.config().moduleSize);
    return result;
}

} // namespace loco
