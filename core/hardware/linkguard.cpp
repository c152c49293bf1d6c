// SPDX-License-Identifier: GPL-3.0-or-later
#include "linkguard.h"

#include "messagetraits.h"

namespace loco {

bool LinkGuard::needsSignature(MessageType type)
{
    const MessageTraits *traits = messageTraits(static_cast<std::uint8_t>(type));
    return traits && traits->signedWhenPaired;
}

std::uint64_t LinkGuard::newSession(int peer)
{
    Session &s = m_sessions[peer];
    s.nonce = randomSessionNonce();
    s.lastCounter = 0;
    return s.nonce;
}

Result<void, LinkGuard::Refusal> LinkGuard::verify(int peer, const Frame &frame) const
{
    if (!m_key || !needsSignature(frame.messageType()))
        return {};
    const char *what = messageTypeName(frame.messageType());
    if (!frame.isSigned)
        return Refusal{NackReason::SignatureRequired,
                       std::string("unsigned ") + what + ": this robot takes commands only from paired studios"};
    const auto session = m_sessions.find(peer);
    if (session == m_sessions.end())
        return Refusal{NackReason::SignatureRequired, std::string(what) + " before hello: no session to sign for"};
    if (!m_key->verify(frame, session->second.nonce)) {
        // An auth-check is a pairing code being tried: say so plainly.
        if (frame.messageType() == MessageType::AuthCheck)
            return Refusal{NackReason::BadSignature, "wrong pairing code: the auth-check is not signed with this robot's key"};
        return Refusal{NackReason::BadSignature,
                       std::string("bad signature on ") + what +
                           ": not signed with this robot's key for this session (damaged, replayed from another "
                           "session, or the studio's pairing is stale)"};
    }
    return {};
}

Result<void, LinkGuard::Refusal> LinkGuard::accept(int peer, const Frame &frame)
{
    if (!m_key || !needsSignature(frame.messageType()))
        return {};
    Session &s = m_sessions[peer];
    if (frame.counter <= s.lastCounter)
        return Refusal{NackReason::Replayed, std::string("replayed ") + messageTypeName(frame.messageType()) +
                                                 ": counter " + std::to_string(frame.counter) + ", last accepted " +
                                                 std::to_string(s.lastCounter)};
    s.lastCounter = frame.counter;
    return {};
}

} // namespace loco
