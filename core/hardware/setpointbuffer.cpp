// SPDX-License-Identifier: GPL-3.0-or-later
#include "setpointbuffer.h"

namespace loco {

bool SetpointBuffer::push(std::uint32_t streamSeq, std::vector<double> targets)
{
    if (m_last && streamSeq <= *m_last) {
        ++m_dropped;
        return false;
    }
    if (m_last && streamSeq > *m_last + 1)
        m_lost += streamSeq - *m_last - 1;
    m_last = streamSeq;
    if (m_capacity == 0)
        return false;
    if (m_queue.size() >= m_capacity) {
        m_queue.pop_front();
        ++m_dropped;
    }
    m_queue.push_back(std::move(targets));
    return true;
}

std::optional<std::vector<double>> SetpointBuffer::pop()
{
    if (m_queue.empty())
        return std::nullopt;
    std::vector<double> front = std::move(m_queue.front());
    m_queue.pop_front();
    return front;
}

void SetpointBuffer::clear()
{
    m_queue.clear();
    m_last.reset();
    m_dropped = 0;
    m_lost = 0;
}

} // namespace loco
