// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <condition_variable>
#include <mutex>
#include <optional>

namespace loco {

// The meeting point of a library that calls its objective synchronously
// (NLopt) on a worker thread and a caller that measures each point when it
// can (an in-process emulator now, a robot over the network later): the
// worker's evaluate() posts the point and waits; the caller's takeRequest()
// picks it up and answer() wakes the worker. One request at a time.
class ObjectiveBridge final
{
public:
    ObjectiveBridge() = default;
    ObjectiveBridge(const ObjectiveBridge &) = delete;
    ObjectiveBridge &operator=(const ObjectiveBridge &) = delete;

    // Worker side. Blocks until the caller answers; nullopt once cancelled
    // (the worker must then unwind without another request).
    std::optional<double> evaluate(const Eigen::VectorXd &x);
    // Worker side: the library has returned; no more requests.
    void finish();

    // Caller side. Blocks until the worker asks for a point or finishes;
    // nullopt when it has finished (or was cancelled).
    std::optional<Eigen::VectorXd> takeRequest();
    void answer(double fitness);
    // Wakes a waiting worker with no answer; every later evaluate() returns
    // nullopt at once.
    void cancel();

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    std::optional<Eigen::VectorXd> m_request;
    std::optional<double> m_answer;
    bool m_finished = false;
    bool m_cancelled = false;
};

} // namespace loco
