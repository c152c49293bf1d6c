// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "frame.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// Payloads of the protocol's messages (docs/protocol.md gives the byte
// layout). Every decoder takes the whole payload and refuses trailing bytes,
// short input and any length beyond the limits below.
namespace protocol {
inline constexpr std::size_t kMaxText = 256;          // names, versions, messages
inline constexpr std::size_t kMaxGridText = 2048;     // canonical grid
inline constexpr std::size_t kMaxModules = 64;
inline constexpr std::size_t kMaxChunk = 2048;
inline constexpr std::uint32_t kMaxGaitBytes = 1024 * 1024;
} // namespace protocol

using Sha256 = std::array<std::uint8_t, 32>;

enum class StartMode : std::uint8_t { Oscillators = 1, Streaming = 2 };

// What the robot does now.
enum class RobotState : std::uint8_t { Idle = 0, Armed = 1, Running = 2, Streaming = 3, Stopping = 4, EStopped = 5 };
// Why the last motion ended.
enum class StopReason : std::uint8_t { None = 0, Command = 1, Watchdog = 2, Emergency = 3, LinkLost = 4, StreamEnded = 5 };
// A module's own view of itself.
enum class ModuleState : std::uint8_t { Ok = 0, Disabled = 1 };
// 4..6: the robot's own diagnosis (docs/protocol.md, "Diagnosis").
enum class ModuleFault : std::uint8_t { None = 0, Tracking = 1, Disabled = 2, Clamped = 3, Stuck = 4, Limp = 5, Weak = 6 };

// Nack reasons; numbers are part of the protocol.
enum class NackReason : std::uint16_t {
    Malformed = 1,
    UnknownType = 2,
    UnsupportedVersion = 3,
    CorruptFrame = 4,
    PayloadTooLarge = 5,
    NotUploading = 6,
    BadOffset = 7,
    Incomplete = 8,
    HashMismatch = 9,
    OrganismMismatch = 10,
    BadGait = 11,
    NoGait = 12,
    ModeUnsupported = 13,
    InMotion = 14,
    BadModule = 15,
    Busy = 16,
    EStopped = 17,
    SignatureRequired = 18, // an unsigned frame that must be signed (pair first)
    BadSignature = 19,      // signed under another key or for another session
    Replayed = 20,          // counter not above the last one of the session
    Controlled = 21,        // another client controls the robot
    ResetRefused = 22,      // the robot takes no reset request (not started with --allow-reset)
};

struct HelloRequest
{
    std::uint32_t nonce = 0;       // a new session; resets the robot's duplicate filter
    std::string client;
};

struct Hello
{
    std::uint32_t inReplyTo = 0;
    std::uint8_t protocolVersion = protocol::kVersion;
    std::string robotId;
    std::string firmware;
    std::vector<std::uint16_t> moduleIds;
    std::string organismName;
    std::string canonicalGrid;     // Organism::canonicalGrid()
    std::string organismHash;      // Organism::contentHash(), 64 hex digits
    std::uint64_t robotTimeUs = 0;
    std::uint32_t heartbeatTimeoutMs = 0;
    std::uint16_t streamBuffer = 0; // setpoint frames the robot buffers
    std::uint8_t state = 0;         // RobotState
    std::string gaitHash;           // committed gait, hex; empty when none
    // Protocol 2: the session nonce signatures of this session cover, whether
    // the robot requires signed frames, and who controls it now.
    std::uint64_t sessionNonce = 0;
    bool signaturesRequired = false;
    std::string controller;         // client id; empty when nobody controls the robot
    std::uint64_t controlledSinceUs = 0; // robot time
};

struct UploadBegin
{
    std::uint32_t totalSize = 0;
    Sha256 sha256{};
};

struct UploadChunk
{
    std::uint32_t offset = 0;
    std::vector<std::uint8_t> data;
};

struct UploadCommit
{
    Sha256 sha256{};
};

struct Start
{
    StartMode mode = StartMode::Oscillators;
    std::uint64_t startTimeUs = 0;  // robot clock; 0 or past: now
    std::uint32_t streamPeriodUs = 0; // streaming only
    // Oscillators only: the motion does not depend on the studio (no
    // watchdog, no stop when its link closes) — a library run that must go on
    // when the studio leaves. Sent as an optional flags byte (bit 0).
    bool detached = false;
};

struct FailedModule
{
    std::uint16_t moduleId = 0;
    std::uint8_t health = 0;        // ModuleHealth: 0 healthy, 1 stuck, 2 limp, 3 weak
    double value = 0;
};

struct SetFailed
{
    std::vector<FailedModule> modules; // the complete set; modules not listed are healthy
};

struct Heartbeat
{
    std::uint64_t clientTimeUs = 0;
};

struct Setpoints
{
    std::uint32_t streamSeq = 0;
    std::vector<float> targets;     // rad, one per module
};

struct TelemetryRequest
{
    std::uint16_t rateHz = 0;       // 0 stops telemetry
};

struct ModuleTelemetry
{
    std::uint16_t moduleId = 0;
    float commanded = 0;            // after clamp and slew limit
    float actual = 0;
    std::uint8_t state = 0;         // ModuleState
    std::uint8_t fault = 0;         // ModuleFault
};

struct Telemetry
{
    std::uint64_t robotTimeUs = 0;
    std::uint8_t state = 0;         // RobotState
    std::uint8_t stopReason = 0;    // StopReason
    float gaitTime = 0;             // s since the gait started
    std::uint32_t streamUnderruns = 0;
    std::uint16_t bufferLevel = 0;
    std::vector<ModuleTelemetry> modules;
};

// Gait libraries (docs/protocol.md, "Gait libraries").
// set-adaptation (0x25): whether the robot switches gaits by its diagnosis.
struct SetAdaptation
{
    bool on = true;
};

// gait-switched (0x43): which gait the robot plays for the scenario it diagnosed.
enum class SwitchChoice : std::uint8_t { Entry = 0, Robust = 1, Kept = 2 };
struct GaitSwitched
{
    std::uint64_t robotTimeUs = 0;
    std::string scenario;           // the diagnosed scenario, FailureScenario text; "" healthy
    SwitchChoice choice = SwitchChoice::Kept;
    std::uint16_t entryIndex = 0;   // Entry: the library entry, from 0
    std::string note;
};

// One module the robot diagnosed as failed (message 0x42).
struct DiagnosedModule
{
    std::uint16_t moduleId = 0;
    std::uint8_t health = 0;        // ModuleHealth: 1 stuck, 2 limp, 3 weak
    float value = 0;                // stuck: the angle (rad); weak: the share of its motion it still makes
    std::uint64_t onsetUs = 0;      // robot time the fault began (estimated)
    std::uint64_t sinceUs = 0;      // robot time it was diagnosed
    bool operator==(const DiagnosedModule &) const = default;
};

// The robot's diagnosis: sent to every telemetry subscriber when it changes
// and with telemetry at most once a second.
struct Diagnosis
{
    std::uint64_t robotTimeUs = 0;
    std::vector<DiagnosedModule> modules; // diagnosed ones only; none: all healthy
};

struct Ack
{
    std::uint32_t inReplyTo = 0;
};

struct Nack
{
    std::uint32_t inReplyTo = 0;
    NackReason reason = NackReason::Malformed;
    std::string message;
};

// Encoders: the frame for a message with the sender's sequence number.
Frame encodeMessage(const HelloRequest &m, std::uint32_t seq);
Frame encodeMessage(const Hello &m, std::uint32_t seq);
Frame encodeMessage(const UploadBegin &m, std::uint32_t seq);
Frame encodeMessage(const UploadChunk &m, std::uint32_t seq);
Frame encodeMessage(const UploadCommit &m, std::uint32_t seq);
Frame encodeMessage(const Start &m, std::uint32_t seq);
Frame encodeMessage(const SetFailed &m, std::uint32_t seq);
Frame encodeMessage(const Heartbeat &m, std::uint32_t seq);
Frame encodeMessage(const Setpoints &m, std::uint32_t seq);
Frame encodeMessage(const TelemetryRequest &m, std::uint32_t seq);
Frame encodeMessage(const Telemetry &m, std::uint32_t seq);
Frame encodeMessage(const SetAdaptation &m, std::uint32_t seq);
Frame encodeMessage(const GaitSwitched &m, std::uint32_t seq);
Frame encodeMessage(const Diagnosis &m, std::uint32_t seq);
Frame encodeMessage(const Ack &m, std::uint32_t seq);
Frame encodeMessage(const Nack &m, std::uint32_t seq);
// Stop, EmergencyStop, AuthCheck and ResetRequest carry no payload.
Frame encodeEmpty(MessageType type, std::uint32_t seq);

// Decoders: nullopt when the payload is malformed for that type.
std::optional<HelloRequest> decodeHelloRequest(const Frame &f);
std::optional<Hello> decodeHello(const Frame &f);
std::optional<UploadBegin> decodeUploadBegin(const Frame &f);
std::optional<UploadChunk> decodeUploadChunk(const Frame &f);
std::optional<UploadCommit> decodeUploadCommit(const Frame &f);
std::optional<Start> decodeStart(const Frame &f);
std::optional<SetFailed> decodeSetFailed(const Frame &f);
std::optional<Heartbeat> decodeHeartbeat(const Frame &f);
std::optional<Setpoints> decodeSetpoints(const Frame &f);
std::optional<TelemetryRequest> decodeTelemetryRequest(const Frame &f);
std::optional<Telemetry> decodeTelemetry(const Frame &f);
std::optional<SetAdaptation> decodeSetAdaptation(const Frame &f);
std::optional<GaitSwitched> decodeGaitSwitched(const Frame &f);
std::optional<Diagnosis> decodeDiagnosis(const Frame &f);
std::optional<Ack> decodeAck(const Frame &f);
std::optional<Nack> decodeNack(const Frame &f);
bool decodeEmpty(const Frame &f);

std::string toHex(const Sha256 &digest);
std::optional<Sha256> sha256FromHex(const std::string &hex);
std::string_view nackReasonName(NackReason reason);
std::string_view robotStateName(RobotState state);
std::string_view stopReasonName(StopReason reason);
std::string_view moduleFaultName(ModuleFault fault);
std::string_view switchChoiceName(SwitchChoice choice); // "entry", "robust", "kept"
// "module 3 stuck at 0.02 rad since 5.41 s (onset 5.00 s)": a diagnosis line for people.
std::string describeDiagnosedModule(const DiagnosedModule &module);

} // namespace loco
