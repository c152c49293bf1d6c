// SPDX-License-Identifier: GPL-3.0-or-later
#include "mpibatchspreader.h"

#include "optim/locomotionproblem.h"
#include "sim/failurescenario.h"

#include <mpi.h>

#include <array>
#include <string>

namespace loco::cli {

namespace {

// A batch's header: what follows, the candidate count and size, the scenario count.
enum : long long { kDone = 0, kBatch = 1 };
using Header = std::array<long long, 4>;

void broadcast(Header &header)
{
    MPI_Bcast(header.data(), static_cast<int>(header.size()), MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

// Scenarios travel as their text, one per line (%.17g values: exact).
std::string joinScenarios(const std::vector<FailureScenario> &scenarios)
{
    std::string text;
    for (const FailureScenario &s : scenarios)
        text += s.toString() + '\n';
    return text;
}

} // namespace

MpiBatchSpreader::MpiBatchSpreader(int rank, int size) : m_rank(rank), m_size(size) {}

MpiBatchSpreader::~MpiBatchSpreader()
{
    if (m_rank == 0) {
        Header done{kDone, 0, 0, 0};
        broadcast(done);
    }
}

std::vector<double> MpiBatchSpreader::gather(const std::vector<double> &share, std::size_t jobs) const
{
    // Rank r holds jobs r, r + size, r + 2·size, ... (shareOfBatch), in order.
    const std::size_t size = static_cast<std::size_t>(m_size);
    std::vector<int> counts(size), offsets(size);
    int offset = 0;
    for (std::size_t r = 0; r < size; ++r) {
        counts[r] = static_cast<int>(r < jobs ? (jobs - r + size - 1) / size : 0);
        offsets[r] = offset;
        offset += counts[r];
    }
    std::vector<double> byRank(m_rank == 0 ? jobs : 0);
    MPI_Gatherv(share.data(), static_cast<int>(share.size()), MPI_DOUBLE, byRank.data(), counts.data(), offsets.data(),
                MPI_DOUBLE, 0, MPI_COMM_WORLD);
    if (m_rank != 0)
        return {};
    std::vector<double> flat(jobs);
    for (std::size_t r = 0; r < size; ++r)
        for (int k = 0; k < counts[r]; ++k)
            flat[r + static_cast<std::size_t>(k) * size] = byRank[static_cast<std::size_t>(offsets[r] + k)];
    return flat;
}

std::vector<double> MpiBatchSpreader::spread(const LocomotionProblem &problem,
                                             const std::vector<Eigen::VectorXd> &candidates,
                                             const std::vector<FailureScenario> &scenarios, Evaluator &local)
{
    const long long dimension = candidates.empty() ? 0 : candidates.front().size();
    Header header{kBatch, static_cast<long long>(candidates.size()), dimension, static_cast<long long>(scenarios.size())};
    broadcast(header);
    std::vector<double> packed;
    packed.reserve(candidates.size() * static_cast<std::size_t>(dimension));
    for (const Eigen::VectorXd &x : candidates)
        packed.insert(packed.end(), x.data(), x.data() + x.size());
    MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::string text = joinScenarios(scenarios);
    long long length = static_cast<long long>(text.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);

    // Every rank holds the same drawn physics (the same request and seed).
    const std::size_t jobs = candidates.size() * scenarios.size() * problem.physicsCount();
    const std::vector<double> share =
        problem.evaluateJobs(candidates, scenarios, shareOfBatch(jobs, m_rank, m_size), local);
    return gather(share, jobs);
}

Result<void> MpiBatchSpreader::serve(const LocomotionProblem &problem, Evaluator &local)
{
    for (;;) {
        Header header{};
        broadcast(header);
        if (header[0] == kDone)
            return success();
        const std::size_t count = static_cast<std::size_t>(header[1]);
        const Eigen::Index dimension = static_cast<Eigen::Index>(header[2]);
        std::vector<double> packed(count * static_cast<std::size_t>(dimension));
        MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
        long long length = 0;
        MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
        std::string text(static_cast<std::size_t>(length), '\0');
        MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);

        std::vector<Eigen::VectorXd> candidates;
        for (std::size_t c = 0; c < count; ++c)
            candidates.push_back(Eigen::Map<const Eigen::VectorXd>(packed.data() + c * static_cast<std::size_t>(dimension),
                                                                    dimension));
        std::vector<FailureScenario> scenarios;
        for (std::size_t start = 0; start < text.size();) {
            const std::size_t end = text.find('\n', start);
            auto scenario = FailureScenario::parse(std::string_view(text).substr(start, end - start),
                                                   problem.organism().moduleCount());
            if (!scenario)
                return plainError("rank " + std::to_string(m_rank)
                                  + ": a batch's failure scenario does not fit this robot: " + scenario.error().message);
            scenarios.push_back(std::move(*scenario));
            start = end + 1;
        }
        if (static_cast<long long>(scenarios.size()) != header[3])
            return plainError("rank " + std::to_string(m_rank) + ": a batch arrived with "
                              + std::to_string(scenarios.size()) + " failure scenarios, " + std::to_string(header[3])
                              + " announced");
        const std::size_t jobs = count * scenarios.size() * problem.physicsCount();
        gather(problem.evaluateJobs(candidates, scenarios, shareOfBatch(jobs, m_rank, m_size), local), jobs);
    }
}

} // namespace loco::cli
