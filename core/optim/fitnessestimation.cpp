// SPDX-License-Identifier: GPL-3.0-or-later
#include "fitnessestimation.h"

#include <cmath>

namespace loco {

double similarity(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Bounds &bounds)
{
    const Eigen::Index n = a.size();
    if (n == 0)
        return 1.0;
    const Eigen::ArrayXd scaled = (a - b).array() / bounds.range().array();
    return 1.0 - std::sqrt(scaled.square().sum() / double(n));
}

RatedFitness estimateFitness(const Eigen::VectorXd &child, std::span<const EstimationParent> parents,
                             const Bounds &bounds)
{
    double weightSum = 0, weightedFitness = 0, weightSquares = 0;
    for (const EstimationParent &p : parents) {
        // A parent farther than the box diagonal would weigh negatively; it
        // tells nothing about the child.
        const double w = std::max(0.0, similarity(child, *p.position, bounds)) * p.rated.reliability;
        weightSum += w;
        weightedFitness += w * p.rated.fitness;
        weightSquares += w * w;
    }
    if (!(weightSum > 0))
        return {0.0, 0.0};
    return {weightedFitness / weightSum, weightSquares / weightSum};
}

bool needsTrueEvaluation(const RatedFitness &estimate, double rMin, double trueEvaluationFloor, Random &random)
{
    const bool drawn = random.uniform() < trueEvaluationFloor;
    return drawn || estimate.reliability < rMin;
}

} // namespace loco
