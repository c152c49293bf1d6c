#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace loco {

// Wire constants of the LocoStudio robot protocol (docs/protocol.md).
namespace protocol {
inline constexpr std::uint8_t kMagic[4] = {'L', 'O', 'C', 'O'};
inline constexpr std::uint8_t kVersion = 1;
inline constexpr std::size_t kHeaderSize = 20;   // magic .. header CRC
inline constexpr std::size_t kTrailerSize = 4;   // frame CRC
inline constexpr std::size_t kMaxPayload = 4096;
inline constexpr std::size_t kMaxFrameSize = kHeaderSize + kMaxPayload + kTrailerSize;
} // namespace protocol

// Message type codes; the numbers are part of the protocol.
enum class MessageType : std::uint8_t {
    HelloRequest = 0x01,
    Hello = 0x02,
    UploadBegin = 0x10,
    UploadChunk = 0x11,
    UploadCommit = 0x12,
    Start = 0x20,
    Stop = 0x21,
    EmergencyStop = 0x22,
    SetFailed = 0x23,
    Heartbeat = 0x30,
    Setpoints = 0x31,
    TelemetryRequest = 0x40,
    Telemetry = 0x41,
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
    std::uint8_t type = 0;
    std::uint32_t seq = 0;
    std::vector<std::uint8_t> payload;

    MessageType messageType() const { return static_cast<MessageType>(type); }
};

// The bytes of one frame: header (with its own CRC-32), payload, CRC-32 of
// header and payload. Payloads above kMaxPayload are the caller's bug and
// are cut to the limit so nothing oversized ever goes on the wire.
std::vector<std::uint8_t> encodeFrame(const Frame &frame);

} // namespace loco
