// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "experiment/runscheduler.h"

namespace loco::cli {

// Spreads a study's runs over MPI ranks: rank 0 hands out run indices and
// writes every result; ranks 1.. run them (each with its own thread pool) and
// send back the files' bytes, so the study is byte-for-byte what one process writes.
class MpiScheduler final : public RunScheduler
{
public:
    MpiScheduler(int rank, int size) : m_rank(rank), m_size(size) {}

    Result<Outcome> run(const std::vector<std::size_t> &pending, const RunExecutor &execute, const ResultSink &sink,
                        const std::function<bool()> &cancelled) override;

private:
    Result<Outcome> schedule(const std::vector<std::size_t> &pending, const ResultSink &sink,
                             const std::function<bool()> &cancelled);
    Result<Outcome> work(const RunExecutor &execute, const std::function<bool()> &cancelled);

    int m_rank;
    int m_size;
};

} // namespace loco::cli
