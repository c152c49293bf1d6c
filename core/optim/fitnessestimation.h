// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "random.h"

#include <Eigen/Core>

#include <span>

namespace loco {

// A fitness value with how much it can be trusted: 1 for a simulated
// (true) value, less for an estimate (thesis 3.2.3).
struct RatedFitness
{
    double fitness = 0;
    double reliability = 1;
};

// Eq. 3.10: S = 1 − sqrt(mean_i ((x1_i − x2_i) / (ub_i − lb_i))²), in [0, 1]
// for points inside the box.
double similarity(const Eigen::VectorXd &a, const Eigen::VectorXd &b, const Bounds &bounds);

struct EstimationParent
{
    const Eigen::VectorXd *position;
    RatedFitness rated;
};

// Eqs. 3.11–3.14 for any number of parents: f = Σ S_i r_i f_i / Σ S_i r_i,
// r = Σ (S_i r_i)² / Σ S_i r_i. With Σ S_i r_i = 0 the estimate has
// reliability 0 (and fitness 0), so it is always evaluated truly.
RatedFitness estimateFitness(const Eigen::VectorXd &child, std::span<const EstimationParent> parents,
                             const Bounds &bounds);

// Alg. 6's decision: evaluate truly when rnd(0,1) < P'_E or the estimate's
// reliability is below r_min. Draws exactly one random number.
bool needsTrueEvaluation(const RatedFitness &estimate, double rMin, double trueEvaluationFloor, Random &random);

} // namespace loco
