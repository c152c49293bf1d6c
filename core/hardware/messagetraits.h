// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "frame.h"

#include <cstdint>

namespace loco {

// Which side of the link sends a message type.
enum class MessageSender : std::uint8_t { Studio, Robot };

// What the protocol says of one message type (docs/protocol.md, "Messages"):
// the codec names it from here, the robot's guard asks whether it must be
// signed, and the robot's session whether it is a request and whether only
// the controller may send it.
struct MessageTraits
{
    MessageType type;
    const char *name;        // "upload-chunk": for messages and logs
    MessageSender sender;
    bool signedWhenPaired;   // a paired robot takes it only signed for the session
    bool request;            // answered by ack or nack; the answer is kept for a retransmission
    bool controllerOnly;     // refused from other clients while one controls the moving robot
};

// Every type this version knows, by code.
//   Emergency stop, hello-request and telemetry-request are never signed:
//   any peer can always stop the robot and see it. A heartbeat is signed (it
//   renews the controller's lease) but not answered; setpoints are signed and
//   controller-only, and not answered 50 times a second. An emergency stop
//   is acted on every time it arrives, so it is no request to deduplicate.
inline constexpr MessageTraits kMessageTraits[] = {
    // type                            name                 sender                  signed request controller
    {MessageType::HelloRequest,     "hello-request",     MessageSender::Studio, false, false, false},
    {MessageType::Hello,            "hello",             MessageSender::Robot,  false, false, false},
    {MessageType::AuthCheck,        "auth-check",        MessageSender::Studio, true,  true,  false},
    {MessageType::UploadBegin,      "upload-begin",      MessageSender::Studio, true,  true,  true},
    {MessageType::UploadChunk,      "upload-chunk",      MessageSender::Studio, true,  true,  true},
    {MessageType::UploadCommit,     "upload-commit",     MessageSender::Studio, true,  true,  true},
    {MessageType::Start,            "start",             MessageSender::Studio, true,  true,  true},
    {MessageType::Stop,             "stop",              MessageSender::Studio, true,  true,  true},
    {MessageType::EmergencyStop,    "emergency-stop",    MessageSender::Studio, false, false, false},
    {MessageType::SetFailed,        "set-failed",        MessageSender::Studio, true,  true,  true},
    {MessageType::ResetRequest,     "reset-request",     MessageSender::Studio, true,  true,  true},
    {MessageType::Heartbeat,        "heartbeat",         MessageSender::Studio, true,  false, false},
    {MessageType::Setpoints,        "setpoints",         MessageSender::Studio, true,  false, true},
    {MessageType::TelemetryRequest, "telemetry-request", MessageSender::Studio, false, true,  false},
    {MessageType::Telemetry,        "telemetry",         MessageSender::Robot,  false, false, false},
    {MessageType::SetAdaptation,    "set-adaptation",    MessageSender::Studio, true,  true,  true},
    {MessageType::GaitSwitched,     "gait-switched",     MessageSender::Robot,  false, false, false},
    {MessageType::Diagnosis,        "diagnosis",         MessageSender::Robot,  false, false, false},
    {MessageType::Ack,              "ack",               MessageSender::Robot,  false, false, false},
    {MessageType::Nack,             "nack",              MessageSender::Robot,  false, false, false},
};

// The traits of the type `code` names; nullptr for one this version does not know.
const MessageTraits *messageTraits(std::uint8_t code);

} // namespace loco
