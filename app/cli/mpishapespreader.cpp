// SPDX-License-Identifier: GPL-3.0-or-later
#include "mpishapespreader.h"

#include "optim/locomotionproblem.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"
#include "sim/failurescenario.h"

#include <mpi.h>

#include <array>

namespace loco::cli {

namespace {

// What follows a header: nothing (done), a robot's grid, or a batch (its
// candidate count and size, its scenario count).
enum : long long { kDone = 0, kRobot = 1, kBatch = 2 };
using Header = std::array<long long, 4>;

void broadcast(Header &header)
{
    MPI_Bcast(header.data(), static_cast<int>(header.size()), MPI_LONG_LONG, 0, MPI_COMM_WORLD);
}

void broadcast(std::string &text)
{
    long long length = static_cast<long long>(text.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    text.resize(static_cast<std::size_t>(length));
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
}

} // namespace

MpiShapeSpreader::MpiShapeSpreader(int rank, int size, const ShapeSearchSettings &settings)
    : m_rank(rank), m_size(size), m_settings(settings)
{
}

MpiShapeSpreader::~MpiShapeSpreader()
{
    if (m_rank == 0) {
        Header done{kDone, 0, 0, 0};
        broadcast(done);
    }
}

std::vector<double> MpiShapeSpreader::gather(const std::vector<double> &share, std::size_t jobs) const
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

std::vector<double> MpiShapeSpreader::spread(const LocomotionProblem &problem,
                                             const std::vector<Eigen::VectorXd> &candidates,
                                             const std::vector<FailureScenario> &scenarios, Evaluator &local)
{
    if (problem.organism().contentHash() != m_sentHash) {
        Header robot{kRobot, 0, 0, 0};
        broadcast(robot);
        std::string grid = writeGrid(problem.organism());
        broadcast(grid);
        m_sentHash = problem.organism().contentHash();
    }
    const long long dimension = candidates.empty() ? 0 : candidates.front().size();
    Header header{kBatch, static_cast<long long>(candidates.size()), dimension, static_cast<long long>(scenarios.size())};
    broadcast(header);
    std::vector<double> packed;
    packed.reserve(candidates.size() * static_cast<std::size_t>(dimension));
    for (const Eigen::VectorXd &x : candidates)
        packed.insert(packed.end(), x.data(), x.data() + x.size());
    MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    std::string text; // scenarios as their text, one per line (%.17g values: exact)
    for (const FailureScenario &s : scenarios)
        text += s.toString() + '\n';
    broadcast(text);
    const std::size_t jobs = candidates.size() * scenarios.size() * problem.physicsCount();
    return gather(problem.evaluateJobs(candidates, scenarios, shareOfBatch(jobs, m_rank, m_size), local), jobs);
}

Result<void> MpiShapeSpreader::serve(Evaluator &local)
{
    std::optional<LocomotionProblem> problem;
    const EvaluationSettings evaluation{m_settings.task, m_settings.weights, m_settings.seconds};
    const std::string me = "rank " + std::to_string(m_rank) + ": ";
    for (;;) {
        Header header{};
        broadcast(header);
        if (header[0] == kDone)
            return success();
        if (header[0] == kRobot) {
            std::string grid;
            broadcast(grid);
            const GridParseResult parsed = parseGrid(grid, "shape.grid");
            if (!parsed.ok())
                return plainError(me + "a shape from rank 0 does not parse: " + parsed.errors.front().message);
            problem.emplace(parsed.organism, m_settings.kind, evaluation, m_settings.sim, FailureTraining());
            continue;
        }
        if (!problem)
            return plainError(me + "a batch arrived before its robot");
        const std::size_t count = static_cast<std::size_t>(header[1]);
        const Eigen::Index dimension = static_cast<Eigen::Index>(header[2]);
        std::vector<double> packed(count * static_cast<std::size_t>(dimension));
        MPI_Bcast(packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
        std::string text;
        broadcast(text);
        std::vector<Eigen::VectorXd> candidates;
        for (std::size_t c = 0; c < count; ++c)
            candidates.push_back(Eigen::Map<const Eigen::VectorXd>(packed.data() + c * static_cast<std::size_t>(dimension),
                                                                    dimension));
        std::vector<FailureScenario> scenarios;
        for (std::size_t start = 0; start < text.size();) {
            const std::size_t end = text.find('\n', start);
            auto scenario = FailureScenario::parse(std::string_view(text).substr(start, end - start),
                                                   problem->organism().moduleCount());
            if (!scenario)
                return plainError(me + "a batch's failure scenario does not fit its robot: " + scenario.error().message);
            scenarios.push_back(std::move(*scenario));
            start = end + 1;
        }
        if (static_cast<long long>(scenarios.size()) != header[3])
            return plainError(me + "a batch arrived with " + std::to_string(scenarios.size()) + " scenarios, "
                              + std::to_string(header[3]) + " announced");
        const std::size_t jobs = count * scenarios.size() * problem->physicsCount();
        gather(problem->evaluateJobs(candidates, scenarios, shareOfBatch(jobs, m_rank, m_size), local), jobs);
    }
}

} // namespace loco::cli
