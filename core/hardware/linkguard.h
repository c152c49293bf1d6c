// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "frame.h"
#include "linkkey.h"
#include "messages.h"
#include "result.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace loco {

// The robot's check of signed frames (docs/protocol.md, "Signed frames").
// With a key, every frame that changes the robot must be signed for the
// peer's current session (the nonce the robot gave in its hello) with a
// counter above the session's last: unsigned, wrongly signed and replayed
// frames are refused, and say which. Without a key (an unpaired robot on
// loopback) everything passes. Emergency stop, hello-request and
// telemetry-request never need a signature: any peer can always stop the
// robot and see it.
class LinkGuard final
{
public:
    struct Refusal
    {
        NackReason reason;
        std::string message;
    };

    explicit LinkGuard(std::optional<LinkKey> key) : m_key(std::move(key)) {}

    bool signaturesRequired() const { return m_key.has_value(); }
    // Its traits say so (messagetraits.h); false for an unknown type.
    static bool needsSignature(MessageType type);

    // A new session for `peer`: a fresh random nonce, counters from zero.
    std::uint64_t newSession(int peer);
    void forget(int peer) { m_sessions.erase(peer); }

    // Is the frame signed, for this session, under the robot's key? (A
    // retransmission passes this too; acting on it is the caller's choice.)
    // A refusal is the nack to answer with.
    Result<void, Refusal> verify(int peer, const Frame &frame) const;
    // Takes a verified frame's counter as the session's last, or refuses it
    // as a replay.
    Result<void, Refusal> accept(int peer, const Frame &frame);

private:
    struct Session
    {
        std::uint64_t nonce = 0;
        std::uint64_t lastCounter = 0;
    };

    std::optional<LinkKey> m_key;
    std::map<int, Session> m_sessions;
};

} // namespace loco
