// SPDX-License-Identifier: GPL-3.0-or-later
#include "mpischeduler.h"

#include <mpi.h>

#include <chrono>
#include <deque>
#include <optional>
#include <thread>

namespace loco::cli {

namespace {

// Rank 0 to a worker: a run index, or one of these.
constexpr int kControlTag = 1;
constexpr long long kStop = -1;
constexpr long long kCancel = -2;
// A worker to rank 0: a status byte, then the result or a message.
constexpr int kReplyTag = 2;
constexpr char kResult = 'R', kCancelled = 'C', kFailed = 'E';

void sendControl(int worker, long long value)
{
    MPI_Send(&value, 1, MPI_LONG_LONG, worker, kControlTag, MPI_COMM_WORLD);
}

} // namespace

Result<RunScheduler::Outcome> MpiScheduler::run(const std::vector<std::size_t> &pending, const RunExecutor &execute,
                                                const ResultSink &sink, const std::function<bool()> &cancelled)
{
    return m_rank == 0 ? schedule(pending, sink, cancelled) : work(execute, cancelled);
}

Result<RunScheduler::Outcome> MpiScheduler::schedule(const std::vector<std::size_t> &pending, const ResultSink &sink,
                                                     const std::function<bool()> &cancelled)
{
    std::optional<Error> failure; // the first run or write that failed
    std::deque<std::size_t> queue(pending.begin(), pending.end());
    std::vector<bool> busy(static_cast<std::size_t>(m_size), false);
    int active = 0;
    for (int w = 1; w < m_size; ++w) {
        if (!queue.empty() && !cancelled()) {
            sendControl(w, static_cast<long long>(queue.front()));
            queue.pop_front();
            busy[static_cast<std::size_t>(w)] = true;
            ++active;
        } else {
            sendControl(w, kStop);
        }
    }
    bool stopping = false, interrupted = false;
    while (active > 0) {
        if (!stopping && cancelled()) {
            // Workers may not have seen the signal (e.g. only rank 0 got it).
            stopping = interrupted = true;
            for (int w = 1; w < m_size; ++w) {
                if (busy[static_cast<std::size_t>(w)])
                    sendControl(w, kCancel);
            }
        }
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, kReplyTag, MPI_COMM_WORLD, &flag, &status);
        if (!flag) {
            // Polls instead of blocking so a signal is noticed and rank 0 uses no core.
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        QByteArray reply(count, Qt::Uninitialized);
        MPI_Recv(reply.data(), count, MPI_BYTE, status.MPI_SOURCE, kReplyTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const int worker = status.MPI_SOURCE;
        const char kind = reply.isEmpty() ? kFailed : reply.front();
        if (kind == kResult) {
            const auto result = RunResult::deserialize(reply.mid(1));
            const Result<void> taken =
                result ? sink(*result) : Result<void>(plainError("a corrupt result from rank " + std::to_string(worker)));
            if (!taken && !failure) {
                failure = taken.error();
                stopping = true;
            }
        } else if (kind == kCancelled) {
            interrupted = true;
            stopping = true;
        } else if (!failure) {
            failure = plainError("rank " + std::to_string(worker) + ": " + reply.mid(1).toStdString());
            stopping = true;
        }
        if (!stopping && cancelled())
            stopping = interrupted = true;
        if (!stopping && !queue.empty()) {
            sendControl(worker, static_cast<long long>(queue.front()));
            queue.pop_front();
        } else {
            sendControl(worker, kStop);
            busy[static_cast<std::size_t>(worker)] = false;
            --active;
        }
    }
    if (failure)
        return *failure;
    return interrupted || !queue.empty() ? Outcome::Interrupted : Outcome::Finished;
}

Result<RunScheduler::Outcome> MpiScheduler::work(const RunExecutor &execute, const std::function<bool()> &cancelled)
{
    std::optional<Error> failure; // this rank's last failed run
    bool cancelReceived = false;
    const auto stopNow = [&] {
        int flag = 0;
        MPI_Iprobe(0, kControlTag, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
        if (flag) {
            long long value = 0; // only a cancel comes while a run is in flight
            MPI_Recv(&value, 1, MPI_LONG_LONG, 0, kControlTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            cancelReceived = cancelReceived || value == kCancel;
        }
        return cancelReceived || cancelled();
    };
    Outcome outcome = Outcome::Finished;
    for (;;) {
        long long value = 0;
        MPI_Recv(&value, 1, MPI_LONG_LONG, 0, kControlTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (value == kStop)
            break;
        if (value == kCancel)
            continue; // arrived after the run it meant had finished
        const auto result = execute(static_cast<std::size_t>(value), stopNow);
        QByteArray reply;
        if (!result) {
            reply = QByteArray(1, kFailed) + QByteArray::fromStdString(result.error().toString());
            failure = result.error();
        } else if (*result) {
            reply = QByteArray(1, kResult) + (*result)->serialize();
        } else {
            reply = QByteArray(1, kCancelled);
            outcome = Outcome::Interrupted;
        }
        MPI_Send(reply.data(), static_cast<int>(reply.size()), MPI_BYTE, 0, kReplyTag, MPI_COMM_WORLD);
    }
    if (failure)
        return *failure;
    return outcome;
}

} // namespace loco::cli
