// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "messages.h"
#include "result.h"

#include <cstdint>
#include <span>
#include <vector>

namespace loco {

// Robot side of a gait upload: collects chunks in order and hands out the
// bytes only when all arrived and their SHA-256 equals the announced one, so
// a partial or corrupted upload never reaches the motors.
class UploadAssembler final
{
public:
    // Starts over; a previous partial upload is forgotten. A refusal is the
    // nack reason to answer with.
    Result<void, NackReason> begin(std::uint32_t totalSize, const Sha256 &sha256);
    // Chunks must arrive in order; a repeated chunk (a retransmission) that
    // matches what is held is accepted again.
    Result<void, NackReason> chunk(std::uint32_t offset, std::span<const std::uint8_t> data);
    // The verified bytes; on a refusal other than Incomplete the upload is gone.
    Result<std::vector<std::uint8_t>, NackReason> commit(const Sha256 &sha256);
    void abort();

    bool active() const { return m_active; }
    std::uint32_t received() const { return static_cast<std::uint32_t>(m_bytes.size()); }

private:
    bool m_active = false;
    std::uint32_t m_total = 0;
    Sha256 m_sha{};
    std::vector<std::uint8_t> m_bytes;
};

// SHA-256 of bytes (QCryptographicHash).
Sha256 sha256Of(std::span<const std::uint8_t> bytes);

} // namespace loco
