// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "result.h"

#include <Eigen/Core>
#include <QJsonObject>

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// What an optimizer reports after each tell(): the progress record's core.
struct OptimizerStats
{
    int iteration = 0;              // completed iterations (tell() calls)
    double bestFitness = 0;         // best true fitness found so far
    Eigen::VectorXd best;           // where it was found
    double meanFitness = 0;         // over the current population/swarm (true and estimated values)
    double stdFitness = 0;
    long long estimatedEvaluations = 0; // fitness values estimated instead of simulated, so far
};

// An ask/tell optimizer over a box, maximizing fitness. It never simulates:
// ask() gives the candidates that need a true fitness this iteration (with
// fitness estimation, others are estimated internally), tell() takes those
// fitness values in the same order. Its whole state, including the random
// generator, serializes, so a run can stop and resume bit-identically.
class Optimizer
{
public:
    virtual ~Optimizer() = default;

    virtual std::string_view method() const = 0;   // "pso", "fe-pso", "ga", "fe-ga", "cmaes", "hybrid"
    virtual std::vector<Eigen::VectorXd> ask() = 0;
    virtual void tell(std::span<const double> fitness) = 0;
    virtual OptimizerStats stats() const = 0;

    // The method's settings as one line of text, recorded in results.
    virtual std::string settingsText() const = 0;
    virtual QJsonObject saveState() const = 0;
    // Restores a saveState() of the same method and dimension; an error (of
    // no file: the caller names the checkpoint) for anything else, leaving
    // the optimizer unchanged.
    virtual Result<void> restoreState(const QJsonObject &state) = 0;
};

} // namespace loco
