// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "framedecoder.h"
#include "gait/gaitlibrary.h"
#include "linkkey.h"
#include "pairingstore.h"
#include "linkurl.h"
#include "messages.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>
#include <span>

namespace loco {

class Transport;

// The studio's end of a robot link, for the CLI and the GUI alike: never
// blocks, reports through signals. Commands queue and go one at a time,
// each retransmitted until acknowledged; a lost link is reopened with
// backoff and an interrupted upload starts over (the robot discards partial
// uploads). Heartbeats go out automatically while connected, if the robot
// takes them (robotTakesCommands()).
class RobotClient final : public QObject
{
    Q_OBJECT
public:
    struct Options
    {
        int connectTimeoutMs = 3000;
        int connectAttempts = 4;      // per (re)connection, with backoff 0.2, 0.4, 0.8 s ...
        int commandTimeoutMs = 250;   // per transmission
        int commandAttempts = 10;
        int heartbeatMs = 200;
        int chunkSize = 1024;
        int uploadAttempts = 3;       // whole uploads, after reconnections
        bool reconnect = true;
    };

    explicit RobotClient(QObject *parent = nullptr);
    ~RobotClient() override;

    void setOptions(const Options &options) { m_options = options; }
    // Where the robot's key is looked up when its hello asks for signed
    // frames (default: the user's PairingStore); an explicit key wins.
    void setPairingStore(const PairingStore &store) { m_store = store; }
    void setKey(std::optional<LinkKey> key) { m_explicitKey = std::move(key); }
    // The robot wants signed frames and this client has its key.
    bool isSigning() const { return m_key.has_value(); }
    // The robot obeys unsigned frames: anyone who reaches it can move it.
    bool robotIsUnpaired() const { return m_ready && !m_hello.signaturesRequired; }
    // The robot wants signed frames and this client has no key for it.
    bool pairingMissing() const { return m_ready && m_hello.signaturesRequired && !m_key; }
    // Frames that must be signed would be accepted: the robot is unpaired,
    // or this client holds a key it has not just begun to check and the
    // robot has not refused (a stale pairing). Heartbeats and setpoints go
    // only then: a heartbeat is a controller's lease, and an observer
    // without the key could hold none (the robot would refuse and log each).
    bool robotTakesCommands() const;
    // Sends a signed auth-check (commandAcked(AuthCheck) when the key is right).
    void checkPairing();
    // Pairs this session: signs from now on with `key` and checks it with an
    // auth-check (the caller stores the key once acked).
    void pair(const LinkKey &key);
    const Options &options() const { return m_options; }

    void connectTo(const LinkUrl &url);
    void disconnectFromRobot();
    bool isConnected() const { return m_ready; }
    // The robot's last hello; its gaitHash follows this client's committed uploads.
    const Hello &hello() const { return m_hello; }
    // "tcp://127.0.0.1:4000": whom errors are about.
    QString peerName() const;
    // The robot's clock now, estimated from the last hello or telemetry.
    std::uint64_t robotTimeUs() const;

    // Queued commands; each ends in commandAcked or commandNacked (or, for
    // the upload, uploadFinished / uploadFailed).
    void uploadGait(const QByteArray &gaitJson);
    // Uploads a gait library as a bundle (librarybundle.h), signed with the
    // robot's key when it is paired; the same signals as uploadGait.
    void pushLibrary(const loco::GaitLibrary &library);
    // Whether the robot switches gaits by its own diagnosis (set-adaptation).
    void setAdaptation(bool on);
    // `detached` (oscillators only): the robot goes on when this studio leaves.
    void start(StartMode mode, int delayMs, int streamPeriodUs = 0, bool detached = false);
    void setFailed(const SetFailed &modules);
    void requestTelemetry(int rateHz);
    // Asks the robot to put its body back to the rest pose (only robots
    // started with --allow-reset take it, and only when idle): commandAcked
    // or commandNacked(ResetRequest, ResetRefused or InMotion, ...).
    void requestReset();
    // Goes before every queued command and drops queued starts.
    void stop();
    // Sent at once, three copies, repeated until acknowledged
    // (emergencyStopAcked); the queue is dropped.
    void emergencyStop();
    // Setpoint streaming: unacknowledged, numbered, fire and forget.
    void sendSetpoints(std::span<const double> targets);
    // Diagnostics and tests: a silent studio without closing the link.
    void setHeartbeatsEnabled(bool enabled) { m_heartbeats = enabled; }
    int pendingCommands() const { return static_cast<int>(m_queue.size()); }
    int reconnections() const { return m_reconnections; }
    int retransmissions() const { return m_retransmissions; }

Q_SIGNALS:
    void connected();
    void helloReceived(const loco::Hello &hello);
    void reconnecting(const QString &reason, int attempt);
    void uploadProgress(qint64 done, qint64 total);
    void uploadFinished(const QString &sha256Hex);
    // `refused`: the robot refused the gait itself (another organism, invalid file).
    void uploadFailed(const QString &message, bool refused);
    void commandAcked(loco::MessageType type);
    void commandNacked(loco::MessageType type, loco::NackReason reason, const QString &message);
    void emergencyStopAcked();
    void telemetryReceived(const loco::Telemetry &telemetry);
    // The robot switched gaits by its diagnosis (or kept its gait), 0x43.
    void gaitSwitched(const loco::GaitSwitched &event);
    // The robot's own diagnosis of its modules (message 0x42): on every
    // change and about once a second.
    void diagnosisReceived(const loco::Diagnosis &diagnosis);
    void errorOccurred(const QString &message);
    void disconnected();

private:
    struct Pending
    {
        Frame frame;          // seq assigned on first transmission
        bool sent = false;
        int attempts = 0;
        bool upload = false;
        qint64 uploadDone = 0; // bytes acknowledged once this is acked
        int startDelayMs = -1; // Start: time fixed on first transmission
    };

    void openLink();
    void onOpened();
    void onClosed(const QString &reason);
    void onFailed(const QString &reason);
    void onBytes(const QByteArray &bytes);
    void onFrame(const Frame &frame);
    void pump();
    void transmit(Pending &p);
    void onTimeout();
    void finishHead(bool ok, NackReason reason, const QString &message);
    void queueUpload(bool first);
    void setUploadBytes(std::span<const std::uint8_t> bytes);
    void sendEmergencyCopies();
    void failUpload(const QString &message, bool refused = false);
    void sendNow(Frame frame);
    void signIfNeeded(Frame &frame);
    void noteRobotTime(std::uint64_t us);

    Options m_options;
    LinkUrl m_url;
    Transport *m_transport = nullptr;
    FrameDecoder m_decoder;
    std::deque<Pending> m_queue;
    std::uint32_t m_seq = 1;
    std::uint32_t m_streamSeq = 0;
    bool m_ready = false;
    bool m_wanted = false;     // the user wants the link up
    bool m_heartbeats = true;
    int m_connectAttempt = 0;
    int m_reconnections = 0;
    int m_retransmissions = 0;
    Hello m_hello;
    PairingStore m_store;
    std::optional<LinkKey> m_explicitKey;
    std::optional<LinkKey> m_key;   // the key of this session's robot, when it wants signatures
    std::uint64_t m_counter = 0;    // of this session's signed frames
    bool m_leaseRefused = false;    // the robot refused a heartbeat's signature this session
    struct KeysBeforePairing
    {
        std::optional<LinkKey> explicitKey, key;
    };
    std::optional<KeysBeforePairing> m_keyBeforePairing; // restored when the robot refuses a pairing
    std::uint64_t m_robotTimeBase = 0;
    QElapsedTimer m_robotClock;
    QTimer m_commandTimer;
    QTimer m_heartbeatTimer;
    QTimer m_backoffTimer;
    QTimer m_estopTimer;
    std::vector<std::uint32_t> m_estopSeqs;
    int m_estopAttempts = 0;
    QElapsedTimer m_clientClock;
    // The gait being uploaded, kept to start over after a reconnection.
    QByteArray m_gait;
    Sha256 m_gaitSha{};
    int m_uploadAttempt = 0;
    bool m_uploading = false;
    // The library being pushed: its bundle is signed per session (the key
    // is known once the robot's hello asked for signatures).
    std::optional<GaitLibrary> m_library;
};

} // namespace loco
