// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace loco {

// Wire constants of the LocoStudio robot protocol (docs/protocol.md).
namespace protocol {
inline constexpr std::uint8_t kMagic[4] = {'L', 'O', 'C', 'O'};
// 2: signed frames (flag kSignedFlag, an auth block after the payload).
// Version 1 frames are still decoded, so a protocol 1 peer gets an answer
// it can read ("pairing required") instead of silence.
inline constexpr std::uint8_t kVersion = 2;
inline constexpr std::uint8_t kOldVersion = 1;
inline constexpr std::uint16_t kSignedFlag = 0x0001;
inline constexpr std::size_t kHeaderSize = 20;   // magic .. header CRC
inline constexpr std::size_t kAuthSize = 24;     // u64 counter, 16-byte truncated HMAC-SHA256
inline constexpr std::size_t kMacSize = 16;
inline constexpr std::size_t kTrailerSize = 4;   // frame CRC
inline constexpr std::size_t kMaxPayload = 4096;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kAuthSize + kTrailerSize;
} // namespace protocol

// Message type codes; the numbers are part of the protocol.
enum class MessageType : std::uint8_t {
    HelloRequest = 0x01,
    Hello = 0x02,
    AuthCheck = 0x03,
    UploadBegin = 0x10,
    UploadChunk = 0x11,
    UploadCommit = 0x12,
    Start = 0x20,
    Stop = 0x21,
    EmergencyStop = 0x22,
    SetFailed = 0x23,
    ResetRequest = 0x24, // back to the rest pose; only robots started for studies take it
    SetAdaptation = 0x25, // gait libraries: switch by the robot's diagnosis, on or off
    Heartbeat = 0x30,
    Setpoints = 0x31,
    TelemetryRequest = 0x40,
    Telemetry = 0x41,
    Diagnosis = 0x42,    // the robot's own diagnosis of its modules
    GaitSwitched = 0x43, // gait libraries: the robot switched (or kept) its gait
    Ack = 0x50,
    Nack = 0x51,
};

// Whether `code` names a type this version knows.
bool isKnownMessageType(std::uint8_t code);
// "upload-chunk", "emergency-stop", ... for messages and logs.
const char *messageTypeName(MessageType type);

// One frame as the codec sees it: the type code is kept raw so an unknown
// type still reaches the handler, which answers it with a nack.
struct Frame
{
    std::uint8_t version = protocol::kVersion;
    std::uint8_t type = 0;
    std::uint32_t seq = 0;
    std::vector<std::uint8_t> payload;
    // A signed frame (linkkey.h): the sender's counter, strictly increasing
    // within a session, and the MAC over header, payload, session nonce and
    // counter.
    bool isSigned = false;
    std::uint64_t counter = 0;
    std::array<std::uint8_t, protocol::kMacSize> mac{};

    MessageType messageType() const { return static_cast<MessageType>(type); }
};

// The bytes of one frame: header (with its own CRC-32), payload, the auth
// block when signed, CRC-32 of all before it. Payloads above kMaxPayload are
// the caller's bug and are cut to the limit so nothing oversized ever goes
// on the wire. A version 1 frame is written without flags or auth block.
std::vector<std::uint8_t> encodeFrame(const Frame &frame);
// The first 16 header bytes (magic .. payload length) as encodeFrame writes
// them: what a signature covers of the header.
std::array<std::uint8_t, 16> frameHeaderBytes(const Frame &frame);

} // namespace loco
