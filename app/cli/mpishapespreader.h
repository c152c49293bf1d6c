// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/batchspreader.h"
#include "result.h"
#include "shapes/shapesearch.h"

#include <optional>
#include <string>

namespace loco::cli {

// One `loco shapes` under mpirun or srun. Every shape is another robot, so
// unlike MpiBatchSpreader (one problem for the whole run) rank 0 sends the
// robot's grid whenever a batch is of another robot than the one before;
// the other ranks rebuild the problem from it and the search's settings
// (CPG, task, weights, physics: the same on every rank). Scenarios travel
// with each batch. Collective calls only (broadcast, gather), in lockstep.
class MpiShapeSpreader final : public BatchSpreader
{
public:
    MpiShapeSpreader(int rank, int size, const ShapeSearchSettings &settings);
    ~MpiShapeSpreader() override; // rank 0: releases the workers
    MpiShapeSpreader(const MpiShapeSpreader &) = delete;
    MpiShapeSpreader &operator=(const MpiShapeSpreader &) = delete;

    // Rank 0.
    std::vector<double> spread(const LocomotionProblem &problem, const std::vector<Eigen::VectorXd> &candidates,
                               const std::vector<FailureScenario> &scenarios, Evaluator &local) override;

    // The other ranks: simulate the share of every batch rank 0 sends, until
    // it is done. An error when a robot or a batch cannot be read.
    Result<void> serve(Evaluator &local);

private:
    std::vector<double> gather(const std::vector<double> &share, std::size_t jobs) const;

    int m_rank;
    int m_size;
    ShapeSearchSettings m_settings;
    std::string m_sentHash; // rank 0: the robot the workers hold
};

} // namespace loco::cli
