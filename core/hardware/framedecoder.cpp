// SPDX-License-Identifier: GPL-3.0-or-later
#include "framedecoder.h"

#include "crc32.h"

#include <algorithm>
#include <cstring>

namespace loco {

namespace {

std::uint32_t get32(const std::uint8_t *p)
{
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
           (std::uint32_t(p[3]) << 24);
}

DecodeEvent failure(DecodeError error, bool seqKnown, std::uint32_t seq)
{
    DecodeEvent e;
    e.error = error;
    e.seqKnown = seqKnown;
    e.seq = seq;
    return e;
}

} // namespace

void FrameDecoder::reset()
{
    m_buffer.clear();
    m_start = 0;
}

void FrameDecoder::drop(std::size_t n)
{
    m_start += n;
    if (m_start >= m_buffer.size()) {
        m_buffer.clear();
        m_start = 0;
    }
}

std::vector<DecodeEvent> FrameDecoder::feed(std::span<const std::uint8_t> bytes)
{
    using namespace protocol;
    std::vector<DecodeEvent> events;
    std::size_t taken = 0;
    while (true) {
        // Top up the buffer to at most one maximal frame, so a flood of input
        // never grows memory.
        if (m_start > 0 && m_start >= m_buffer.size() / 2) {
            m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(m_start));
            m_start = 0;
        }
        const std::size_t room = kMaxFrameSize - std::min(kMaxFrameSize, m_buffer.size() - m_start);
        const std::size_t n = std::min(room, bytes.size() - taken);
        m_buffer.insert(m_buffer.end(), bytes.begin() + static_cast<std::ptrdiff_t>(taken),
                        bytes.begin() + static_cast<std::ptrdiff_t>(taken + n));
        taken += n;

        const std::uint8_t *p = m_buffer.data() + m_start;
        const std::size_t avail = m_buffer.size() - m_start;
        // Find the magic; a partial magic at the end may still complete.
        std::size_t at = 0;
        while (at < avail) {
            const std::size_t cmp = std::min<std::size_t>(4, avail - at);
            if (std::memcmp(p + at, kMagic, cmp) == 0)
                break;
            ++at;
        }
        if (at > 0) {
            m_garbage += at;
            drop(at);
            continue;
        }
        if (avail < kHeaderSize) {
            if (taken < bytes.size())
                continue;
            break;
        }
        const std::uint32_t seq = get32(p + 8);
        const std::uint32_t length = get32(p + 12);
        if (crc32(std::span(p, 16)) != get32(p + 16)) {
            events.push_back(failure(DecodeError::CorruptHeader, false, 0));
            m_garbage += 1;
            drop(1);
            continue;
        }
        if (p[4] != kVersion && p[4] != kOldVersion) {
            events.push_back(failure(DecodeError::UnsupportedVersion, true, seq));
            drop(1);
            continue;
        }
        if (length > kMaxPayload) {
            events.push_back(failure(DecodeError::PayloadTooLarge, true, seq));
            drop(kHeaderSize);
            continue;
        }
        // Version 1 had no flags; in version 2 bit 0 says an auth block follows the payload.
        const bool signedFrame = p[4] == kVersion && (p[6] & kSignedFlag) != 0;
        const std::size_t body = kHeaderSize + length + (signedFrame ? kAuthSize : 0);
        const std::size_t total = body + kTrailerSize;
        if (avail < total) {
            if (taken < bytes.size())
                continue;
            break;
        }
        if (crc32(std::span(p, body)) != get32(p + body)) {
            events.push_back(failure(DecodeError::CorruptPayload, true, seq));
            drop(total);
            continue;
        }
        DecodeEvent e;
        e.ok = true;
        e.frame.version = p[4];
        e.frame.type = p[5];
        e.frame.seq = seq;
        e.frame.payload.assign(p + kHeaderSize, p + kHeaderSize + length);
        if (signedFrame) {
            const std::uint8_t *auth = p + kHeaderSize + length;
            e.frame.isSigned = true;
            e.frame.counter = std::uint64_t(get32(auth)) | (std::uint64_t(get32(auth + 4)) << 32);
            std::copy(auth + 8, auth + kAuthSize, e.frame.mac.begin());
        }
        events.push_back(std::move(e));
        drop(total);
    }
    return events;
}

} // namespace loco
