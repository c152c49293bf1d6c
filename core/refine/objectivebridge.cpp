// SPDX-License-Identifier: GPL-3.0-or-later
#include "objectivebridge.h"

namespace loco {

std::optional<double> ObjectiveBridge::evaluate(const Eigen::VectorXd &x)
{
    std::unique_lock lock(m_mutex);
    if (m_cancelled)
        return std::nullopt;
    m_request = x;
    m_answer.reset();
    m_changed.notify_all();
    m_changed.wait(lock, [this] { return m_answer.has_value() || m_cancelled; });
    if (m_cancelled) {
        m_request.reset();
        return std::nullopt;
    }
    const double fitness = *m_answer;
    m_answer.reset();
    return fitness;
}

void ObjectiveBridge::finish()
{
    std::lock_guard lock(m_mutex);
    m_finished = true;
    m_request.reset();
    m_changed.notify_all();
}

std::optional<Eigen::VectorXd> ObjectiveBridge::takeRequest()
{
    std::unique_lock lock(m_mutex);
    m_changed.wait(lock, [this] { return m_request.has_value() || m_finished || m_cancelled; });
    if (!m_request || m_cancelled)
        return std::nullopt;
    return m_request;
}

void ObjectiveBridge::answer(double fitness)
{
    std::lock_guard lock(m_mutex);
    if (!m_request)
        return;
    // Taken now, so that a takeRequest() before the worker wakes waits for
    // the next point instead of returning this one again.
    m_request.reset();
    m_answer = fitness;
    m_changed.notify_all();
}

void ObjectiveBridge::cancel()
{
    std::lock_guard lock(m_mutex);
    m_cancelled = true;
    m_changed.notify_all();
}

} // namespace loco
