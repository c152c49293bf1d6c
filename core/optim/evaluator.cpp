// SPDX-License-Identifier: GPL-3.0-or-later
#include "evaluator.h"

#include <utility>

namespace loco {

Evaluator::Evaluator(int threads, ThreadPriority priority)
{
    if (threads <= 0)
        threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int i = 1; i < threads; ++i)
        m_workers.emplace_back([this, priority] {
            if (priority == ThreadPriority::Background)
                lowerThisThreadPriority();
            workerLoop();
        });
}

Evaluator::~Evaluator()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread &t : m_workers)
        t.join();
}

void Evaluator::work(const std::function<void(std::size_t)> &job)
{
    for (;;) {
        std::size_t index;
        {
            std::lock_guard lock(m_mutex);
            if (m_next >= m_count)
                return;
            index = m_next++;
        }
        try {
            job(index);
        } catch (...) {
            std::lock_guard lock(m_mutex);
            if (!m_error)
                m_error = std::current_exception();
        }
        std::lock_guard lock(m_mutex);
        if (++m_finished == m_count)
            m_done.notify_all();
    }
}

void Evaluator::workerLoop()
{
    long long seenBatch = 0;
    for (;;) {
        const std::function<void(std::size_t)> *job;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_batch != seenBatch; });
            if (m_stop)
                return;
            seenBatch = m_batch;
            if (m_job == nullptr || m_next >= m_count)
                continue; // woke after the batch was already done
            job = m_job;
            ++m_busyWorkers;
        }
        work(*job);
        std::lock_guard lock(m_mutex);
        if (--m_busyWorkers == 0)
            m_done.notify_all();
    }
}

void Evaluator::run(std::size_t count, const std::function<void(std::size_t)> &job)
{
    if (count == 0)
        return;
    {
        std::lock_guard lock(m_mutex);
        m_job = &job;
        m_count = count;
        m_next = 0;
        m_finished = 0;
        m_error = nullptr;
        ++m_batch;
    }
    m_wake.notify_all();
    work(job);
    std::unique_lock lock(m_mutex);
    // Wait for every job and for every worker to have left the batch, so the
    // next batch cannot be picked up with a stale job pointer.
    m_done.wait(lock, [&] { return m_finished == m_count && m_busyWorkers == 0; });
    m_job = nullptr;
    if (m_error)
        std::rethrow_exception(std::exchange(m_error, nullptr));
}

} // namespace loco
