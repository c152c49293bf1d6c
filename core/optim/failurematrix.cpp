// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurematrix.h"

#include "failuretraining.h"
#include "locomotionproblem.h"

#include <algorithm>

namespace loco {

std::optional<std::vector<double>> fitnessUnderFailures(const Organism &organism, const Gait &gait, double seconds,
                                                        const std::vector<FailureScenario> &scenarios,
                                                        Evaluator &evaluator, const FailureMatrixProgress &progress)
{
    const EvaluationSettings settings{gait.task, gait.weights, seconds};
    const LocomotionProblem problem(organism, gait.kind, settings, gait.config, FailureTraining());
    const Eigen::VectorXd x =
        Eigen::Map<const Eigen::VectorXd>(gait.parameters.data(), static_cast<Eigen::Index>(gait.parameters.size()));
    if (!progress)
        return problem.evaluateEach({x}, scenarios, evaluator).front();

    const std::size_t batch = static_cast<std::size_t>(std::max(1, evaluator.threads()));
    std::vector<double> fitness;
    fitness.reserve(scenarios.size());
    for (std::size_t first = 0; first < scenarios.size(); first += batch) {
        const auto begin = scenarios.begin() + static_cast<std::ptrdiff_t>(first);
        const std::vector<FailureScenario> some(
            begin, begin + static_cast<std::ptrdiff_t>(std::min(batch, scenarios.size() - first)));
        const std::vector<double> values = problem.evaluateEach({x}, some, evaluator).front();
        fitness.insert(fitness.end(), values.begin(), values.end());
        if (!progress(static_cast<int>(fitness.size()), static_cast<int>(scenarios.size())))
            return std::nullopt;
    }
    return fitness;
}

} // namespace loco
