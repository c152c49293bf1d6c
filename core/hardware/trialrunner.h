// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "messages.h"
#include "posesample.h"
#include "trialmeasurement.h"

#include "gait/gait.h"
#include "gait/gaitlibrary.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QMetaObject>
#include <QObject>
#include <QString>
#include <QTimer>

#include <optional>
#include <vector>

namespace loco {

class PoseSource;
class RobotClient;

// How one trial on the robot runs.
struct TrialSettings
{
    double seconds = 10;       // of gait, measured from the robot's start instant
    bool requestReset = false; // put back by a reset request (robots started with --allow-reset), else by hand
    int telemetryHz = 50;
    bool adapt = true;         // a library: whether the robot switches by its diagnosis (set-adaptation)
};

// What a trial gave, and what made it.
struct TrialRecord
{
    TrialMotion motion;
    double fitness = 0;                 // the simulator's task fitness of that motion (module lengths)
    std::vector<PoseSample> poses;      // from just before the start to just after the end
    std::vector<Telemetry> telemetry;   // while it ran
    QString robotId;
    QString firmware;                   // names engine and profile on loco-robotd
    QString gaitHash;                   // SHA-256 of the gait file's bytes, hex
    QString poseSource;                 // the pose source's URL
    QString peer;                       // the robot link's URL
    double seconds = 0;
    bool reset = false;                 // put back by a reset request
    bool uploaded = false;              // false: the robot already held the gait
    // A library trial: every gait switch the robot reported while it ran.
    bool library = false;
    std::vector<GaitSwitched> switches;
    double startTime = 0;               // robot time (s) the gait started: switches' gait time is theirs minus it
};

// One trial after another on a connected robot: put back (a reset request,
// or putBackNeeded() until confirmPutBack()), upload unless the robot holds
// the gait already, telemetry on, start the oscillators, record poses and
// telemetry for `seconds` of robot time, stop, measure (trialmeasurement.h).
// Never blocks. Ends every run() in exactly one of trialFinished or
// trialFailed (naming the peer and what went wrong: no pose within 1 s, the
// link lost, a nack, the robot stopping on its own). Calibration and
// refinement run many trials through one runner.
class TrialRunner final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TrialRunner)
public:
    // Neither is owned; both must outlive the runner. The pose source is
    // opened if it is not.
    TrialRunner(RobotClient &client, PoseSource &poses, QObject *parent = nullptr);
    ~TrialRunner() override;

    // A trial of `gait` (its file's bytes and the gait they hold); refused
    // (trialFailed) while one runs.
    void run(const QByteArray &gaitJson, const Gait &gait, const TrialSettings &settings);
    // A trial of a gait library: uploaded every time (its bundle is signed
    // per session), run on the robot's oscillators from its starting gait
    // (the healthy entry, else the robust one), its switches recorded. The
    // fitness counts by the starting gait's task and physics.
    void runLibrary(const GaitLibrary &library, const TrialSettings &settings);
    // The gait a library starts with on the robot.
    static const Gait &startingGait(const GaitLibrary &library);
    // The user has put the robot back on its start mark (after putBackNeeded()).
    void confirmPutBack();
    // Stops the robot and ends the trial (trialFailed "cancelled").
    void cancel();
    bool isRunning() const { return m_phase != Phase::Idle; }

    // Seconds of gait without a pose before a trial fails.
    static constexpr int kPoseTimeoutMs = 1000;

Q_SIGNALS:
    void putBackNeeded();
    // The robot takes no reset request (nack 22, not started with
    // --allow-reset); trialFailed follows. A caller may run again by hand.
    void resetRefused(const QString &message);
    // "resetting", "uploading", "running", ... for a status line.
    void phaseChanged(const QString &phase);
    void trialFinished(const loco::TrialRecord &record);
    void trialFailed(const QString &message);

private:
    enum class Phase { Idle, PuttingBack, Uploading, Telemetry, Starting, Recording, Stopping };

    void begin(const QByteArray &gaitJson, const Gait &gait, const TrialSettings &settings);
    void setPhase(Phase phase, const QString &name);
    void afterPutBack();
    void afterUpload();
    void onPose(const PoseSample &pose);
    void onTelemetry(const Telemetry &telemetry);
    void onAcked(MessageType type);
    void onNacked(MessageType type, NackReason reason, const QString &message);
    void onPoseTimeout();
    void finish();
    void fail(const QString &message);
    void disconnectAll();
    QString peer() const;

    RobotClient &m_client;
    PoseSource &m_poses;
    Phase m_phase = Phase::Idle;
    QByteArray m_gaitJson;
    Gait m_gait;
    TrialSettings m_settings;
    TrialRecord m_record;
    QString m_uploadedHash;       // what this runner last uploaded to this robot
    std::vector<PoseSample> m_trace;
    bool m_started = false;       // a running telemetry told the start instant
    double m_startTime = 0;       // s, robot time
    int m_resetRetries = 0;
    QTimer m_poseTimer;
    QTimer m_resetRetry;
    QTimer m_settle;              // after a reset: the body lands, as the simulator's settle phase
    QTimer m_deadline;            // the whole recording, in wall time
    std::vector<QMetaObject::Connection> m_connections;
    std::optional<GaitLibrary> m_library; // a library trial
};

} // namespace loco
