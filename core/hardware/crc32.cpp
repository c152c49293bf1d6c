// SPDX-License-Identifier: GPL-3.0-or-later
#include "crc32.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace loco {

std::uint32_t crc32(std::span<const std::uint8_t> bytes)
{
    // zlib's crc32() takes at most a uInt of bytes per call; frames are far
    // smaller, but the loop keeps any span right.
    uLong crc = ::crc32(0L, Z_NULL, 0);
    const std::uint8_t *data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const auto chunk = static_cast<uInt>(std::min<std::size_t>(left, std::numeric_limits<uInt>::max()));
        crc = ::crc32(crc, data, chunk);
        data += chunk;
        left -= chunk;
    }
    return static_cast<std::uint32_t>(crc);
}

} // namespace loco
