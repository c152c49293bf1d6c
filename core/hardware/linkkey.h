// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "frame.h"
#include "result.h"

#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace loco {

// A robot's pairing secret: 32 random bytes, shared by the robot and the
// studios paired with it. Frames that change the robot carry a truncated
// HMAC-SHA256 under it (docs/protocol.md, "Signed frames"). Crypto is Qt's
// (QMessageAuthenticationCode, QRandomGenerator::system()), never our own.
class LinkKey
{
public:
    static constexpr std::size_t kSize = 32;

    static LinkKey generate();
    // 64 hex digits, in groups or not ("3f2a-09c1-..." as pairing codes are printed).
    static std::optional<LinkKey> fromText(const QString &text);
    QString toHex() const;
    QString pairingCode() const; // 16 groups of 4 hex digits, easy to read out

    // Reads a key file (the hex on its first line; readBoundedFile,
    // files::kLinkKey); the error names the file.
    static Result<LinkKey> load(const QString &path);
    // Writes it readable and writable by the owner only.
    Result<void> save(const QString &path) const;

    // The MAC of `frame` (its header, payload and counter) in the session
    // whose nonce is `sessionNonce`.
    std::array<std::uint8_t, protocol::kMacSize> mac(const Frame &frame, std::uint64_t sessionNonce) const;
    // Signs `frame` with `counter` (the caller keeps it strictly increasing).
    void sign(Frame &frame, std::uint64_t sessionNonce, std::uint64_t counter) const;
    // The frame's MAC is right for this key and session (compared in constant time).
    bool verify(const Frame &frame, std::uint64_t sessionNonce) const;
    // The full HMAC-SHA256 of `bytes` under this key (a library bundle's
    // signature, librarybundle.h: it covers a whole upload, not a frame).
    std::array<std::uint8_t, 32> hmacSha256(std::span<const std::uint8_t> bytes) const;

    bool operator==(const LinkKey &) const = default;

private:
    std::array<std::uint8_t, kSize> m_bytes{};
};

// A fresh random session nonce (the robot's, one per hello).
std::uint64_t randomSessionNonce();

} // namespace loco
