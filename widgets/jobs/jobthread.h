// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace loco {

// The worker thread of a one-shot background job (gait signals, failure
// matrix, clip export): started once, stopped by a flag the work polls,
// joined by wait() and on destruction. It counts as running until the job
// reports, on the GUI thread, that its last signal went out (done()).
class JobThread final
{
public:
    JobThread() = default;
    ~JobThread()
    {
        cancel();
        wait();
    }
    JobThread(const JobThread &) = delete;
    JobThread &operator=(const JobThread &) = delete;

    // Already started (a job runs once) or still running.
    bool busy() const { return m_thread.joinable() || m_running.load(); }
    // Runs `work` in the thread; false when busy.
    bool start(std::function<void()> work)
    {
        if (busy())
            return false;
        m_cancel = false;
        m_running = true;
        m_thread = std::thread(std::move(work));
        return true;
    }
    void cancel() { m_cancel = true; }
    bool cancelRequested() const { return m_cancel.load(); }
    // Joins the thread, unless called from it.
    void wait()
    {
        if (m_thread.joinable() && m_thread.get_id() != std::this_thread::get_id())
            m_thread.join();
    }
    bool isRunning() const { return m_running.load(); }
    void done() { m_running = false; }

private:
    std::thread m_thread;
    std::atomic<bool> m_cancel{false};
    std::atomic<bool> m_running{false};
};

} // namespace loco
