// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialrunner.h"

#include "posesource.h"
#include "robotclient.h"
#include "uploadassembler.h"

#include <cmath>

namespace loco {

namespace {

// A reset is refused while the robot is still stopping from the last trial
// (hinges slewing back to zero, under a second): asked again this often ...
constexpr int kResetRetryMs = 200;
// ... this many times.
constexpr int kResetRetries = 25;
// Poses kept from before the start: enough to interpolate the start pose.
constexpr double kLeadSeconds = 0.5;
// Beyond the gait's settle time after a reset: timer and link latency.
constexpr int kSettleSlackMs = 100;
// Wall time a recording may take beyond its seconds (link latency, a slow machine).
constexpr int kDeadlineSlackMs = 5000;

} // namespace

TrialRunner::TrialRunner(RobotClient &client, PoseSource &poses, QObject *parent)
    : QObject(parent), m_client(client), m_poses(poses)
{
    m_poseTimer.setSingleShot(true);
    m_poseTimer.setInterval(kPoseTimeoutMs);
    connect(&m_poseTimer, &QTimer::timeout, this, &TrialRunner::onPoseTimeout);
    m_resetRetry.setSingleShot(true);
    connect(&m_resetRetry, &QTimer::timeout, this, [this] {
        if (m_phase == Phase::PuttingBack)
            m_client.requestReset();
    });
    m_settle.setSingleShot(true);
    connect(&m_settle, &QTimer::timeout, this, [this] {
        if (m_phase == Phase::PuttingBack)
            afterPutBack();
    });
    m_deadline.setSingleShot(true);
    connect(&m_deadline, &QTimer::timeout, this, [this] {
        fail(QStringLiteral("%1: the trial did not end in time (last pose at robot time %2 s)")
                 .arg(peer())
                 .arg(m_trace.empty() ? 0.0 : m_trace.back().t, 0, 'f', 3));
    });
}

TrialRunner::~TrialRunner()
{
    if (isRunning() && m_phase >= Phase::Starting)
        m_client.stop();
    disconnectAll();
}

QString TrialRunner::peer() const
{
    return m_client.peerName();
}

void TrialRunner::setPhase(Phase phase, const QString &name)
{
    m_phase = phase;
    Q_EMIT phaseChanged(name);
}

void TrialRunner::disconnectAll()
{
    for (const QMetaObject::Connection &c : m_connections)
        QObject::disconnect(c);
    m_connections.clear();
    m_poseTimer.stop();
    m_resetRetry.stop();
    m_settle.stop();
    m_deadline.stop();
}

void TrialRunner::run(const QByteArray &gaitJson, const Gait &gait, const TrialSettings &settings)
{
    if (!isRunning())
        m_library.reset();
    begin(gaitJson, gait, settings);
}

const Gait &TrialRunner::startingGait(const GaitLibrary &library)
{
    if (const GaitLibraryEntry *healthy = library.find(FailureScenario{}))
        return healthy->gait;
    if (library.robust)
        return *library.robust;
    return library.entries.front().gait;
}

void TrialRunner::runLibrary(const GaitLibrary &library, const TrialSettings &settings)
{
    if (!isRunning()) {
        if (library.entries.empty() && !library.robust) {
            Q_EMIT trialFailed(QStringLiteral("the library has no gait"));
            return;
        }
        m_library = library;
    }
    begin({}, startingGait(library), settings);
}

void TrialRunner::begin(const QByteArray &gaitJson, const Gait &gait, const TrialSettings &settings)
{
    if (isRunning()) {
        Q_EMIT trialFailed(QStringLiteral("%1: a trial is running already").arg(peer()));
        return;
    }
    if (!m_client.isConnected()) {
        Q_EMIT trialFailed(QStringLiteral("%1: not connected to the robot").arg(peer()));
        return;
    }
    if (!(settings.seconds > 0 && settings.seconds <= 3600)) {
        Q_EMIT trialFailed(QStringLiteral("a trial lasts (0, 3600] s, not %1").arg(settings.seconds));
        return;
    }
    m_gaitJson = gaitJson;
    m_gait = gait;
    m_settings = settings;
    m_trace.clear();
    m_started = false;
    m_startTime = 0;
    m_resetRetries = 0;
    m_record = TrialRecord{};
    const Hello &hello = m_client.hello();
    m_record.robotId = QString::fromStdString(hello.robotId);
    m_record.firmware = QString::fromStdString(hello.firmware);
    m_record.library = m_library.has_value();
    if (!m_library) // a library's bundle hash is known once uploaded
        m_record.gaitHash = QString::fromStdString(toHex(sha256Of(
            std::span(reinterpret_cast<const std::uint8_t *>(gaitJson.constData()), std::size_t(gaitJson.size())))));
    m_record.poseSource = m_poses.url();
    m_record.peer = peer();
    m_record.seconds = settings.seconds;
    m_record.reset = settings.requestReset;

    m_connections = {
        connect(&m_poses, &PoseSource::poseReceived, this, &TrialRunner::onPose),
        connect(&m_poses, &PoseSource::errorOccurred, this,
                [this](const QString &message) {
                    // Malformed lines are skipped and the trial goes on; a
                    // source that stops sending fails by the pose timeout.
                    if (!m_poses.isOpen())
                        fail(QStringLiteral("%1: %2").arg(peer(), message));
                }),
        connect(&m_client, &RobotClient::commandAcked, this, &TrialRunner::onAcked),
        connect(&m_client, &RobotClient::commandNacked, this, &TrialRunner::onNacked),
        connect(&m_client, &RobotClient::telemetryReceived, this, &TrialRunner::onTelemetry),
        connect(&m_client, &RobotClient::gaitSwitched, this,
                [this](const GaitSwitched &event) {
                    if (m_phase == Phase::Recording || m_phase == Phase::Stopping)
                        m_record.switches.push_back(event);
                }),
        connect(&m_client, &RobotClient::uploadFinished, this,
                [this](const QString &sha) {
                    if (m_phase != Phase::Uploading)
                        return;
                    m_uploadedHash = sha;
                    m_record.uploaded = true;
                    if (m_library)
                        m_record.gaitHash = sha;
                    afterUpload();
                }),
        connect(&m_client, &RobotClient::uploadFailed, this,
                [this](const QString &message, bool) {
                    if (m_phase == Phase::Uploading)
                        fail(QStringLiteral("%1: upload failed: %2").arg(peer(), message));
                }),
        connect(&m_client, &RobotClient::reconnecting, this,
                [this](const QString &reason, int) { fail(QStringLiteral("%1: link lost: %2").arg(peer(), reason)); }),
        connect(&m_client, &RobotClient::disconnected, this,
                [this] { fail(QStringLiteral("%1: link lost").arg(peer())); }),
    };
    if (!m_poses.isOpen())
        m_poses.open();
    m_poseTimer.start();

    setPhase(Phase::PuttingBack, settings.requestReset ? QStringLiteral("resetting") : QStringLiteral("put back"));
    if (settings.requestReset)
        m_client.requestReset();
    else
        Q_EMIT putBackNeeded();
}

void TrialRunner::confirmPutBack()
{
    if (m_phase == Phase::PuttingBack && !m_settings.requestReset)
        afterPutBack();
}

void TrialRunner::afterPutBack()
{
    if (m_library) {
        setPhase(Phase::Uploading, QStringLiteral("uploading"));
        m_client.pushLibrary(*m_library);
        return;
    }
    if (m_client.hello().gaitHash == m_record.gaitHash.toStdString() || m_uploadedHash == m_record.gaitHash) {
        afterUpload();
        return;
    }
    setPhase(Phase::Uploading, QStringLiteral("uploading"));
    m_client.uploadGait(m_gaitJson);
}

void TrialRunner::afterUpload()
{
    setPhase(Phase::Telemetry, QStringLiteral("telemetry"));
    if (m_library)
        m_client.setAdaptation(m_settings.adapt); // queued ahead of the telemetry request; a nack fails the trial
    m_client.requestTelemetry(m_settings.telemetryHz);
}

void TrialRunner::onAcked(MessageType type)
{
    switch (m_phase) {
    case Phase::PuttingBack:
        if (type == MessageType::ResetRequest) {
            // A reset body is rebuilt just above the floor; the simulator
            // lets it land for settleTime before the gait, and so do we, or
            // the first steps push a body still in the air (a trial after a
            // reset walked 13 % short without this).
            m_settle.start(int(m_gait.config.settleTime * 1000) + kSettleSlackMs);
        }
        break;
    case Phase::Telemetry:
        if (type == MessageType::TelemetryRequest) {
            setPhase(Phase::Starting, QStringLiteral("starting"));
            m_client.start(StartMode::Oscillators, 0);
        }
        break;
    case Phase::Starting:
        if (type == MessageType::Start) {
            setPhase(Phase::Recording, QStringLiteral("running"));
            m_deadline.start(int(m_settings.seconds * 1000) + kDeadlineSlackMs);
        }
        break;
    case Phase::Stopping:
        if (type == MessageType::Stop)
            finish();
        break;
    default:
        break;
    }
}

void TrialRunner::onNacked(MessageType type, NackReason reason, const QString &message)
{
    if (!isRunning())
        return;
    if (m_phase == Phase::PuttingBack && type == MessageType::ResetRequest && reason == NackReason::InMotion &&
        ++m_resetRetries <= kResetRetries) {
        m_resetRetry.start(kResetRetryMs); // still stopping from the last trial
        return;
    }
    const QString why = QStringLiteral("%1: the robot refused %2: %3").arg(peer(), QLatin1String(messageTypeName(type)), message);
    if (type == MessageType::ResetRequest && reason == NackReason::ResetRefused)
        Q_EMIT resetRefused(why);
    fail(why);
}

void TrialRunner::onPose(const PoseSample &pose)
{
    if (!isRunning())
        return;
    m_poseTimer.start();
    if (!m_trace.empty() && pose.t < m_trace.back().t)
        return; // a late datagram: the trace stays in time order
    m_trace.push_back(pose);
    if (!m_started) {
        // Before the start only the last moments matter.
        while (m_trace.size() > 2 && m_trace.front().t < pose.t - kLeadSeconds)
            m_trace.erase(m_trace.begin());
        return;
    }
    if (m_phase == Phase::Recording && pose.t >= m_startTime + m_settings.seconds) {
        setPhase(Phase::Stopping, QStringLiteral("stopping"));
        m_client.stop();
    }
}

void TrialRunner::onTelemetry(const Telemetry &telemetry)
{
    if (m_phase != Phase::Recording && m_phase != Phase::Stopping)
        return;
    const auto state = static_cast<RobotState>(telemetry.state);
    if (!m_started) {
        if (state != RobotState::Running)
            return; // a sample from before the start
        // The start instant in robot time, as the robot itself counts gait time.
        m_startTime = double(telemetry.robotTimeUs) * 1e-6 - double(telemetry.gaitTime);
        m_started = true;
    }
    if (m_phase == Phase::Recording && state != RobotState::Running) {
        fail(QStringLiteral("%1: the robot stopped on its own (%2, stop reason %3)")
                 .arg(peer(), QLatin1String(robotStateName(state).data()),
                      QLatin1String(stopReasonName(static_cast<StopReason>(telemetry.stopReason)).data())));
        return;
    }
    m_record.telemetry.push_back(telemetry);
}

void TrialRunner::onPoseTimeout()
{
    fail(QStringLiteral("%1: no pose from %2 within %3 s%4")
             .arg(peer(), m_poses.url())
             .arg(kPoseTimeoutMs / 1000.0)
             .arg(m_trace.empty() ? QStringLiteral(" (is the tracker running?)")
                                  : QStringLiteral(" (last at robot time %1 s)").arg(m_trace.back().t, 0, 'f', 3)));
}

void TrialRunner::finish()
{
    disconnectAll();
    m_phase = Phase::Idle;
    auto motion = measureTrial(m_trace, m_startTime, m_startTime + m_settings.seconds);
    if (!motion) {
        Q_EMIT trialFailed(QStringLiteral("%1: %2: %3").arg(peer(), m_poses.url(), QString::fromStdString(motion.error().message)));
        return;
    }
    m_record.motion = *motion;
    m_record.startTime = m_startTime;
    m_record.fitness = trialFitness(*motion, m_gait.task, m_gait.weights, m_gait.config.moduleSize);
    m_record.poses = m_trace;
    Q_EMIT trialFinished(m_record);
}

void TrialRunner::fail(const QString &message)
{
    if (!isRunning())
        return;
    const bool moving = m_phase >= Phase::Starting && m_phase != Phase::Stopping;
    disconnectAll();
    m_phase = Phase::Idle;
    if (moving && m_client.isConnected())
        m_client.stop();
    Q_EMIT trialFailed(message);
}

void TrialRunner::cancel()
{
    if (!isRunning())
        return;
    const bool moving = m_phase >= Phase::Starting;
    disconnectAll();
    m_phase = Phase::Idle;
    if (moving)
        m_client.stop();
    Q_EMIT trialFailed(QStringLiteral("%1: trial cancelled").arg(peer()));
}

} // namespace loco
