// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace loco {

class Evaluator;
class FailureScenario;
class LocomotionProblem;

// Spreads the simulations of one batch over several processes (MPI ranks of
// one `loco optimize`). A problem whose evaluator has a spreader hands it
// every batch; the spreader runs this process's share with
// LocomotionProblem::evaluateJobs on the evaluator's threads. Each simulation
// is deterministic, so the result does not depend on how the batch is split.
class BatchSpreader
{
public:
    virtual ~BatchSpreader() = default;

    // Every simulation's fitness, job j being candidate j / (S·P) under
    // scenario (j / P) % S and drawn physics j % P, for S scenarios and
    // P = problem.physicsCount() physics.
    virtual std::vector<double> spread(const LocomotionProblem &problem, const std::vector<Eigen::VectorXd> &candidates,
                                       const std::vector<FailureScenario> &scenarios, Evaluator &local) = 0;
};

// The jobs of a batch that process `rank` of `ranks` runs: every ranks-th,
// starting at its own number, so long and short simulations mix.
inline std::vector<std::size_t> shareOfBatch(std::size_t jobs, int rank, int ranks)
{
    std::vector<std::size_t> share;
    for (std::size_t j = static_cast<std::size_t>(rank); j < jobs; j += static_cast<std::size_t>(ranks))
        share.push_back(j);
    return share;
}

} // namespace loco
