// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "threadpriority.h"

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace loco {

class BatchSpreader;

// Runs a batch of independent jobs on a fixed pool of worker threads (plain
// std::thread, one of the two places threads live; the GUI's jobs are the
// other). Each job writes its own result slot, so results do not depend on
// the thread count or on which thread ran which job. The destructor joins.
class Evaluator final
{
public:
    // threads <= 0: one per hardware core. With Background, the pool's
    // threads run at the lowest priority (the calling thread is the caller's
    // to lower; see lowerThisThreadPriority).
    explicit Evaluator(int threads = 0, ThreadPriority priority = ThreadPriority::Normal);
    ~Evaluator();
    Evaluator(const Evaluator &) = delete;
    Evaluator &operator=(const Evaluator &) = delete;

    int threads() const { return static_cast<int>(m_workers.size()) + 1; }

    // Calls job(i) for every i in [0, count) and returns when all are done.
    // The calling thread works too. The first exception thrown by a job is
    // rethrown here after the batch has finished.
    void run(std::size_t count, const std::function<void(std::size_t)> &job);

    // Optional: other processes share every simulation batch (see
    // BatchSpreader); not owned, must outlive its use here.
    void setSpreader(BatchSpreader *spreader) { m_spreader = spreader; }
    BatchSpreader *spreader() const { return m_spreader; }

private:
    void workerLoop();
    void work(const std::function<void(std::size_t)> &job);

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(std::size_t)> *m_job = nullptr;
    std::size_t m_count = 0;
    std::size_t m_next = 0;
    std::size_t m_finished = 0;
    long long m_batch = 0;
    int m_busyWorkers = 0;
    bool m_stop = false;
    std::exception_ptr m_error;
    BatchSpreader *m_spreader = nullptr;
};

} // namespace loco
