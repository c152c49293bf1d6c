// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/batchspreader.h"
#include "result.h"

namespace loco::cli {

// One `loco optimize` under mpirun or srun: rank 0 runs the optimizer and
// sends every simulation batch to all ranks; each rank, rank 0 included,
// simulates its share (shareOfBatch) on its own threads and rank 0 gathers
// the fitness. Collective calls only (broadcast, gather), in lockstep.
class MpiBatchSpreader final : public BatchSpreader
{
public:
    MpiBatchSpreader(int rank, int size);
    ~MpiBatchSpreader() override; // rank 0: releases the workers
    MpiBatchSpreader(const MpiBatchSpreader &) = delete;
    MpiBatchSpreader &operator=(const MpiBatchSpreader &) = delete;

    // Rank 0.
    std::vector<double> spread(const LocomotionProblem &problem, const std::vector<Eigen::VectorXd> &candidates,
                               const std::vector<FailureScenario> &scenarios, Evaluator &local) override;

    // The other ranks: simulate the share of every batch rank 0 sends, until
    // it is done. An error when a batch cannot be read.
    Result<void> serve(const LocomotionProblem &problem, Evaluator &local);

private:
    std::vector<double> gather(const std::vector<double> &share, std::size_t jobs) const;

    int m_rank;
    int m_size;
};

} // namespace loco::cli
