// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibration/calibrationrecording.h"
#include "messages.h"
#include "organism/organism.h"
#include "posesample.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <vector>

namespace loco {

class PoseSource;
class RobotClient;

// Records calibration probes on a connected robot (docs/calibration.md,
// "Recording on a robot"): one streaming session at the probes' period
// with telemetry at the robot's highest rate, every probe framed by a
// second of rest so that each starts from rest as its replay does; the
// telemetry is cut into probes by the robot's gait time. With a pose
// source (an overhead tracker, docs/pose-source.md) its poses, in robot
// time, are cut the same way; without one the recording has joint angles
// only. Used by `loco calibrate`
// and the studio's Calibrate dialog.
class CalibrationStreamer final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CalibrationStreamer)

public:
    static constexpr double kRestSeconds = 1.0; // between probes, and before the first
    static constexpr int kTelemetryHz = 100;    // the most a robot session sends
    static constexpr int kPrimedSetpoints = 3;  // ahead of the clock, into the robot's buffer

    explicit CalibrationStreamer(QObject *parent = nullptr);
    ~CalibrationStreamer() override;

    // Starts streaming `probes` to `client`, which has said hello and is
    // `organism`. A robot streams only with a committed gait: one without
    // gets a motionless sine gait first (a committed gait stays as it is).
    void start(RobotClient *client, const Organism &organism, const std::vector<Probe> &probes, const QString &source);
    // Before start(): record its poses too (an open or opening source).
    void setPoseSource(PoseSource *source);
    // Stops the robot; failed("cancelled") follows.
    void cancel();
    double totalSeconds() const;

Q_SIGNALS:
    void progress(double seconds, double total);
    void finished(const loco::CalibrationRecording &recording);
    void failed(const QString &message);

private:
    void tick();
    void startStreaming();
    void onTelemetry(const Telemetry &telemetry);
    void onAcked(MessageType type);
    void onNacked(MessageType type, NackReason reason, const QString &message);
    void finish();
    void fail(const QString &message);
    void disconnectClient();

    QPointer<RobotClient> m_client;
    std::vector<Probe> m_probes;
    QString m_source;
    std::vector<std::vector<double>> m_stream; // every setpoint, rests included
    std::vector<double> m_probeStart;          // s of stream time each probe's rest begins
    double m_period = 0.01;
    long long m_sent = 0;
    bool m_streaming = false;
    bool m_stopping = false;
    QString m_failure;
    std::vector<CalibrationSample> m_telemetry; // t = gait time
    QPointer<PoseSource> m_poseSource;
    std::vector<PoseSample> m_poses;            // t = robot time
    double m_gaitStartRobotTime = -1;           // s, robot time of gait time 0
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::vector<QMetaObject::Connection> m_connections;
};

} // namespace loco
