// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationstreamer.h"

#include "posesource.h"
#include "robotclient.h"

#include "cpg/cpg.h"
#include "gait/gait.h"

#include <QDateTime>

#include <algorithm>
#include <cmath>

namespace loco {

CalibrationStreamer::CalibrationStreamer(QObject *parent) : QObject(parent)
{
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &CalibrationStreamer::tick);
}

CalibrationStreamer::~CalibrationStreamer()
{
    disconnectClient();
}

double CalibrationStreamer::totalSeconds() const
{
    return m_period * static_cast<double>(m_stream.size());
}

void CalibrationStreamer::start(RobotClient *client, const Organism &organism, const std::vector<Probe> &probes,
                                const QString &source)
{
    disconnectClient();
    m_client = client;
    m_probes = probes;
    m_source = source;
    m_stream.clear();
    m_probeStart.clear();
    m_telemetry.clear();
    m_poses.clear();
    m_gaitStartRobotTime = -1;
    m_sent = 0;
    m_streaming = false;
    m_stopping = false;
    m_failure.clear();
    if (!client || probes.empty()) {
        fail(QStringLiteral("nothing to calibrate with"));
        return;
    }
    m_period = probes.front().period;
    const std::size_t modules = probes.front().targets.front().size();
    const auto rest = static_cast<int>(std::lround(kRestSeconds / m_period));
    for (const Probe &p : probes) {
        m_probeStart.push_back(totalSeconds());
        for (int k = 0; k < rest; ++k)
            m_stream.emplace_back(modules, 0.0);
        m_stream.insert(m_stream.end(), p.targets.begin(), p.targets.end());
    }
    for (int k = 0; k < rest; ++k)
        m_stream.emplace_back(modules, 0.0);
    m_connections = {
        connect(client, &RobotClient::telemetryReceived, this, &CalibrationStreamer::onTelemetry),
        connect(client, &RobotClient::commandAcked, this, &CalibrationStreamer::onAcked),
        connect(client, &RobotClient::commandNacked, this, &CalibrationStreamer::onNacked),
        connect(client, &RobotClient::disconnected, this,
                [this] { fail(QStringLiteral("the link to the robot was lost")); }),
        connect(client, &RobotClient::uploadFinished, this, &CalibrationStreamer::startStreaming),
        connect(client, &RobotClient::uploadFailed, this,
                [this](const QString &message) { fail(QStringLiteral("the robot took no rest gait: %1").arg(message)); }),
    };
    if (m_poseSource) {
        m_connections.push_back(connect(m_poseSource, &PoseSource::poseReceived, this,
                                        [this](const PoseSample &pose) { m_poses.push_back(pose); }));
        m_connections.push_back(connect(m_poseSource, &PoseSource::errorOccurred, this, [this](const QString &message) {
            fail(QStringLiteral("pose source %1: %2").arg(m_poseSource ? m_poseSource->url() : QString(), message));
        }));
    }
    if (!client->hello().gaitHash.empty()) {
        startStreaming();
        return;
    }
    const std::vector<double> still(cpgParameterCount(CpgKind::Sine, organism.moduleCount()), 0.0);
    Gait restGait = gaitFor(organism, CpgKind::Sine, still);
    restGait.provenance.method = "calibration rest";
    client->uploadGait(QByteArray::fromStdString(gaitToJson(restGait)));
}

void CalibrationStreamer::setPoseSource(PoseSource *source)
{
    m_poseSource = source;
}

void CalibrationStreamer::startStreaming()
{
    if (!m_client)
        return;
    m_client->requestTelemetry(kTelemetryHz);
    m_client->start(StartMode::Streaming, 0, static_cast<int>(std::lround(m_period * 1e6)));
}

void CalibrationStreamer::cancel()
{
    if (m_client && !m_stopping) {
        m_failure = QStringLiteral("cancelled");
        m_stopping = true;
        m_timer.stop();
        m_client->stop();
    }
}

void CalibrationStreamer::onAcked(MessageType type)
{
    if (type == MessageType::Start && !m_streaming && !m_stopping) {
        m_streaming = true;
        for (int i = 0; i < kPrimedSetpoints && m_sent < static_cast<long long>(m_stream.size()); ++i)
            m_client->sendSetpoints(m_stream[static_cast<std::size_t>(m_sent++)]);
        m_clock.start();
        m_timer.start(std::max(1, static_cast<int>(std::lround(m_period * 1000 / 2))));
    } else if (type == MessageType::Stop && m_stopping) {
        if (m_failure.isEmpty())
            finish();
        else
            fail(m_failure);
    }
}

void CalibrationStreamer::onNacked(MessageType type, NackReason, const QString &message)
{
    if (type == MessageType::TelemetryRequest)
        return;
    fail(QStringLiteral("the robot refused %1: %2").arg(QLatin1String(messageTypeName(type)), message));
}

void CalibrationStreamer::tick()
{
    if (!m_client) {
        fail(QStringLiteral("the link to the robot was lost"));
        return;
    }
    // Every setpoint whose time has come, so a late tick sends two and the
    // stream keeps the robot's clock.
    const double elapsed = double(m_clock.nsecsElapsed()) * 1e-9;
    const auto due = std::min(static_cast<long long>(m_stream.size()),
                              static_cast<long long>(elapsed / m_period) + kPrimedSetpoints);
    while (m_sent < due)
        m_client->sendSetpoints(m_stream[static_cast<std::size_t>(m_sent++)]);
    Q_EMIT progress(std::min(elapsed, totalSeconds()), totalSeconds());
    // The last setpoint is played a few periods after it was sent.
    if (m_sent == static_cast<long long>(m_stream.size()) && elapsed > totalSeconds() + 0.1 && !m_stopping) {
        m_stopping = true;
        m_timer.stop();
        m_client->stop();
    }
}

void CalibrationStreamer::onTelemetry(const Telemetry &t)
{
    if (RobotState(t.state) == RobotState::EStopped && !m_stopping) {
        m_timer.stop();
        fail(QStringLiteral("emergency stop active; the calibration was aborted"));
        return;
    }
    if (!m_streaming || m_stopping || RobotState(t.state) != RobotState::Streaming)
        return;
    if (m_gaitStartRobotTime < 0)
        m_gaitStartRobotTime = double(t.robotTimeUs) * 1e-6 - double(t.gaitTime);
    CalibrationSample s;
    s.t = t.gaitTime;
    const std::size_t modules = m_stream.front().size();
    s.commanded.assign(modules, 0.0);
    s.actual.assign(modules, 0.0);
    for (const ModuleTelemetry &m : t.modules) {
        if (m.moduleId >= 1 && m.moduleId <= modules) {
            s.commanded[m.moduleId - 1u] = m.commanded;
            s.actual[m.moduleId - 1u] = m.actual;
        }
    }
    if (m_telemetry.empty() || s.t >= m_telemetry.back().t)
        m_telemetry.push_back(std::move(s));
}

void CalibrationStreamer::finish()
{
    CalibrationRecording r;
    const Hello &hello = m_client->hello();
    r.robotId = hello.robotId;
    r.firmware = hello.firmware;
    r.organismName = hello.organismName;
    r.organismHash = hello.organismHash;
    r.moduleCount = static_cast<int>(m_stream.front().size());
    r.date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    r.source = m_source.toStdString();
    if (m_poseSource)
        r.source += " poses " + m_poseSource->url().toStdString();
    // Each probe from the middle of the rest before it to the middle of
    // the rest after it, timed from there.
    for (std::size_t i = 0; i < m_probes.size(); ++i) {
        const double from = m_probeStart[i] + kRestSeconds / 2;
        const double to = m_probeStart[i] + kRestSeconds + m_probes[i].duration() + kRestSeconds / 2;
        ProbeRecording p{m_probes[i], {}, {}};
        for (const CalibrationSample &s : m_telemetry) {
            if (s.t >= from && s.t < to) {
                CalibrationSample shifted = s;
                shifted.t = s.t - from;
                p.telemetry.push_back(std::move(shifted));
            }
        }
        for (const PoseSample &pose : m_poses) {
            const double t = pose.t - m_gaitStartRobotTime;
            if (m_gaitStartRobotTime >= 0 && t >= from && t < to)
                p.poses.push_back({t - from, pose.x, pose.y, pose.heading});
        }
        if (p.telemetry.empty()) {
            fail(QStringLiteral("the robot sent no telemetry during probe %1").arg(QString::fromStdString(m_probes[i].name)));
            return;
        }
        r.probes.push_back(std::move(p));
    }
    disconnectClient();
    Q_EMIT finished(r);
}

void CalibrationStreamer::fail(const QString &message)
{
    m_timer.stop();
    if (m_client && m_streaming && !m_stopping) {
        m_stopping = true;
        m_client->stop();
    }
    disconnectClient();
    Q_EMIT failed(message);
}

void CalibrationStreamer::disconnectClient()
{
    for (const auto &c : m_connections)
        disconnect(c);
    m_connections.clear();
    if (m_client)
        m_client->requestTelemetry(0);
}

} // namespace loco
