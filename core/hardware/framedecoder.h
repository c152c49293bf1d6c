// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "frame.h"

#include <cstdint>
#include <span>
#include <vector>

namespace loco {

// Why bytes did not make a frame. A corrupted header cannot be trusted for
// its sequence number; the others come from a header whose CRC held.
enum class DecodeError : std::uint8_t {
    CorruptHeader,       // header CRC failed; resynchronised on the next magic
    UnsupportedVersion,
    PayloadTooLarge,
    CorruptPayload,      // frame CRC failed
};

struct DecodeEvent
{
    bool ok = false;     // a frame, or else an error
    Frame frame;         // when ok
    DecodeError error = DecodeError::CorruptHeader;
    bool seqKnown = false;
    std::uint32_t seq = 0; // of the failed frame, when seqKnown
};

// Turns a byte stream (arriving in pieces of any size) into frames. Never
// holds more than one maximum frame; skips garbage up to the next magic and
// resynchronises after any error, so one bad byte costs at most one frame.
// Plain C++ (fuzzed).
class FrameDecoder final
{
public:
    // Appends bytes and returns what they completed, in stream order.
    std::vector<DecodeEvent> feed(std::span<const std::uint8_t> bytes);
    void reset();

    std::uint64_t garbageBytes() const { return m_garbage; }
    std::size_t buffered() const { return m_buffer.size() - m_start; }

private:
    void drop(std::size_t n);

    std::vector<std::uint8_t> m_buffer;
    std::size_t m_start = 0;
    std::uint64_t m_garbage = 0;
};

} // namespace loco
