// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "framedecoder.h"
#include "gaitswitcher.h"
#include "linkguard.h"
#include "linkkey.h"
#include "messages.h"
#include "messagetraits.h"
#include "modulediagnoser.h"
#include "motionlimiter.h"
#include "setpointbuffer.h"
#include "uploadassembler.h"

#include "gait/gait.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace loco {

// Who a robot is and the limits it enforces.
struct RobotIdentity
{
    std::string robotId = "loco-robotd";
    std::string firmware = "loco-robotd " LOCO_VERSION;
    Organism organism;
    FailureScenario failuresAtStart;        // emulator fault injection
    std::uint32_t heartbeatTimeoutMs = 1000;
    std::uint16_t streamBuffer = 8;
    double hingeLimit = 1.5707963267948966; // rad, the CoSMO hinge range
    double maxSlew = 3.0;                   // rad/s, below the motor's 3.2
    double trackingLimit = 0.5;             // rad of command-angle error ...
    double trackingTime = 0.5;              // ... held this long is a fault
    // The pairing key: with one, frames that change the robot must be
    // signed (linkguard.h); without, the robot is unpaired and obeys anyone
    // who can reach it (loco-robotd allows that on loopback only).
    std::optional<LinkKey> key;
    // Takes reset requests (the plant back to its rest pose): a simulated
    // robot for tests and studies; a real one cannot put itself back.
    bool allowReset = false;
    // Robot time per wall second (loco-robotd --time-scale, for studies).
    // Streamed setpoints come at the studio's wall-clock period, so a robot
    // whose clock runs faster would starve between them and hold each one
    // several steps: it refuses streaming unless this is 1.
    double timeScale = 1;
};

// A frame the robot refused, for its log: who sent it, what it was, why.
struct SecurityEvent
{
    int peer = 0;
    std::string client;   // as the peer's hello-request named it; empty before a hello
    MessageType type = MessageType::Heartbeat;
    NackReason reason = NackReason::Malformed;
    std::string message;  // the nack's message
    // "peer 3 (alice@lab-pc (loco 0.1.0)): bad signature on start ..."
    std::string toString() const;
};

// The robot's side of the protocol without sockets or clocks: frames and
// time go in, reply frames and motor commands come out. Any number of peers
// (connections) may talk to it; the one that started a motion controls the
// robot: the others may watch and emergency-stop it, and are refused
// ("controlled by ...") if they push, start, stop or set failures. The
// controller's lease is its heartbeat: its silence (watchdog) or
// disconnection stops the motion and frees the robot.
class RobotSession final
{
public:
    explicit RobotSession(RobotIdentity identity);

    void peerConnected(int peer);
    void peerDisconnected(int peer, std::uint64_t nowUs);
    // One decoder event from a peer; returns the frames to send back to it.
    std::vector<Frame> handle(int peer, const DecodeEvent &event, std::uint64_t nowUs);
    // One control period: the motor commands (clamped, slew limited) for
    // the measured angles. Also runs the watchdog and, given the measured
    // rates, the robot's own diagnosis of its modules.
    const std::vector<double> &control(std::uint64_t nowUs, double dt, std::span<const double> actual,
                                       std::span<const double> rates = {});
    // Telemetry frames due now, per peer.
    std::vector<std::pair<int, Frame>> telemetryDue(std::uint64_t nowUs);

    RobotState state() const { return m_state; }
    StopReason stopReason() const { return m_stopReason; }
    const std::string &gaitHash() const { return m_gaitHash; }
    const std::optional<Gait> &gait() const { return m_gait; }
    const FailureScenario &failures() const { return m_failures; }
    // Failures the robot starts with (fault injection); SetFailed replaces them.
    void setFailures(const FailureScenario &failures) { m_failures = failures; }
    // Counts for logs and tests.
    std::uint64_t commitsAccepted() const { return m_commits; }
    std::uint64_t nacksSent() const { return m_nacks; }
    // Refused frames since the last call, for the robot's log.
    std::vector<SecurityEvent> takeSecurityEvents() { return std::exchange(m_securityEvents, {}); }
    const RobotIdentity &identity() const { return m_identity; }
    // Whether a reset request was accepted since the last call: the body
    // goes back to its rest pose (the emulator resets its plant).
    bool takeResetRequest() { return std::exchange(m_resetRequested, false); }
    // The robot's own diagnosis of its modules (docs/protocol.md, "Diagnosis"),
    // from commands and measured angles only: never from the injected failures.
    const ModuleDiagnoser &diagnosis() const { return m_diagnoser; }

    // Gait libraries (docs/protocol.md, "Gait libraries"): a committed
    // library is played by the switcher; the committed gait is its starting one.
    const GaitSwitcher *library() const { return m_switcher ? &*m_switcher : nullptr; }
    bool adapting() const { return m_adapt; }
    // The robot's diagnosis for this control period: while oscillators run
    // a library and adaptation is on, switches to the gait it calls for.
    // control() calls it with its diagnoser's scenario() when given the
    // measured rates; tests may call it with a scenario of their own.
    void adaptTo(std::uint64_t nowUs, const FailureScenario &diagnosed);
    // Every switch reported since the motion started.
    const std::vector<GaitSwitched> &switches() const { return m_switches; }
    bool detached() const { return m_detached; }

private:
    struct Peer
    {
        std::uint32_t nextSeq = 1;
        std::uint32_t nonce = 0;
        bool hasSession = false;
        std::uint64_t sessionNonce = 0; // ours, for this peer's signatures
        std::string client;        // as its hello-request named it
        std::uint64_t lastHeardUs = 0;
        std::uint16_t telemetryHz = 0;
        std::uint64_t nextTelemetryUs = 0;
        std::map<std::uint32_t, std::vector<Frame>> replies; // recent requests' replies, by seq
        // Diagnosis messages: the diagnoser's change count last sent, and when.
        std::uint64_t diagnosisSent = ~std::uint64_t(0);
        std::uint64_t diagnosisSentUs = 0;
    };

    std::vector<Frame> dispatch(int peer, Peer &p, const Frame &frame, std::uint64_t nowUs);
    // The answer to a refused frame (a nack; nothing for setpoints), logged; nullopt when it passed.
    std::optional<std::vector<Frame>> refuse(int peer, Peer &p, const Frame &frame,
                                             const Result<void, LinkGuard::Refusal> &passed);
    Result<void, LinkGuard::Refusal> controlledByAnother(int peer, const MessageTraits &traits) const;
    Frame ack(Peer &p, std::uint32_t inReplyTo);
    Frame nack(Peer &p, std::uint32_t inReplyTo, NackReason reason, std::string message = {});
    Frame hello(Peer &p, std::uint32_t inReplyTo, std::uint64_t nowUs);
    std::vector<Frame> commit(int peer, Peer &p, const Frame &frame);
    std::vector<Frame> start(int peer, Peer &p, const Frame &frame, std::uint64_t nowUs);
    std::vector<Frame> commitLibrary(Peer &p, const Frame &frame, std::span<const std::uint8_t> bytes, const Sha256 &sha);
    void stopMotion(StopReason reason);
    bool moving() const;

    RobotIdentity m_identity;
    int m_moduleCount;
    std::map<int, Peer> m_peers;
    RobotState m_state = RobotState::Idle;
    StopReason m_stopReason = StopReason::None;
    std::optional<int> m_motionOwner;
    std::uint64_t m_controlSinceUs = 0;
    LinkGuard m_guard;
    std::vector<SecurityEvent> m_securityEvents;
    UploadAssembler m_upload;
    std::optional<int> m_uploadOwner;
    std::optional<Gait> m_gait;
    std::string m_gaitHash;
    FailureScenario m_failures;
    MotionLimiter m_limiter;
    SetpointBuffer m_stream;
    std::uint64_t m_startUs = 0;
    std::uint64_t m_streamPeriodUs = 0;
    std::uint64_t m_nextSetpointUs = 0;
    std::uint32_t m_underruns = 0;
    std::vector<double> m_targets;   // before the limiter
    std::vector<double> m_actual;
    std::vector<double> m_trackingFor; // s each module has been off its command
    std::vector<bool> m_clamped;
    bool m_holdPending = false;      // emergency: freeze on the next measured angles
    std::uint64_t m_lastControlUs = 0;
    std::uint64_t m_commits = 0;
    std::uint64_t m_nacks = 0;
    bool m_resetRequested = false;

    // Gait libraries.
    std::optional<GaitSwitcher> m_switcher;
    bool m_adapt = true;                   // set-adaptation; on from boot, so a robot alone adapts
    bool m_detached = false;               // the motion goes on without its studio (Start::detached)
    std::vector<GaitSwitched> m_switches;  // this motion's
    std::size_t m_switchesSent = 0;        // of m_switches, sent to the telemetry subscribers
    // The robot's diagnosis (docs/protocol.md, "Diagnosis").
    Frame diagnosisFrame(Peer &p, std::uint64_t nowUs) const;
    ModuleFault diagnosedFault(std::size_t module) const;
    ModuleDiagnoser m_diagnoser;
};

} // namespace loco
