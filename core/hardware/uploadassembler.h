#pragma once

#include "messages.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace loco {

// Robot side of a gait upload: collects chunks in order and hands out the
// bytes only when all arrived and their SHA-256 equals the announced one, so
// a partial or corrupted upload never reaches the motors.
class UploadAssembler final
{
public:
    // Starts over; a previous partial upload is forgotten.
    std::optional<NackReason> begin(std::uint32_t totalSize, const Sha256 &sha256);
    // Chunks must arrive in order; a repeated chunk (a retransmission) that
    // matches what is held is accepted again.
    std::optional<NackReason> chunk(std::uint32_t offset, std::span<const std::uint8_t> data);
    // On success the verified bytes; on failure the reason, and the upload is gone.
    std::optional<NackReason> commit(const Sha256 &sha256, std::vector<std::uint8_t> &bytes);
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
