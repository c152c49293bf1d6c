// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace loco {

// The robot's short queue of streamed setpoints: keeps order by stream
// sequence number, drops late or repeated frames, and when full drops the
// oldest so latency stays bounded.
class SetpointBuffer final
{
public:
    explicit SetpointBuffer(std::size_t capacity) : m_capacity(capacity) {}

    // False when the frame is older than or equal to the last one taken in.
    bool push(std::uint32_t streamSeq, std::vector<double> targets);
    std::optional<std::vector<double>> pop();
    void clear();

    std::size_t size() const { return m_queue.size(); }
    std::size_t capacity() const { return m_capacity; }
    std::uint32_t dropped() const { return m_dropped; }  // late, repeated or overflowed
    std::uint32_t lost() const { return m_lost; }        // gaps in the sequence

private:
    std::size_t m_capacity;
    std::deque<std::vector<double>> m_queue;
    std::optional<std::uint32_t> m_last;
    std::uint32_t m_dropped = 0;
    std::uint32_t m_lost = 0;
};

} // namespace loco
