// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "messages.h"
#include "robotclient.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <memory>
#include <vector>

namespace loco {

class Cpg;

// Drives a robot whose gait couples its modules (nonlinear and feedback
// CPGs): the CPG is integrated here on a precise timer, by the time that
// really passed, and each tick's targets go out as setpoints. The feedback
// CPG reads the measured angles from telemetry. Used by the studio's Hardware
// panel and by `loco push --start`.
class SetpointStreamer final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SetpointStreamer)

public:
    static constexpr double kDefaultRateHz = 50;
    // Sent at once on start(); the robot buffers 8 (Hello::streamBuffer).
    static constexpr int kPrimedSetpoints = 3;

    explicit SetpointStreamer(QObject *parent = nullptr);
    ~SetpointStreamer() override;

    // Builds the gait's CPG for `client`; false if the gait makes none.
    bool prepare(RobotClient *client, const Gait &gait, double rateHz = kDefaultRateHz);
    // The robot accepted Start: send from now on.
    void start();
    void stop();
    // Measured angles for the feedback CPG.
    void noteTelemetry(const Telemetry &telemetry);

    bool isStreaming() const { return m_timer.isActive(); }
    double rateHz() const { return m_rate; }
    // The period to ask the robot for in Start, µs.
    int periodUs() const;
    long long setpointsSent() const { return m_sent; }
    // The time between consecutive timed sends, ms (the primed ones aside).
    const std::vector<double> &sendIntervalsMs() const { return m_intervalsMs; }

private:
    void tick();

    QPointer<RobotClient> m_client;
    std::unique_ptr<Cpg> m_cpg;
    std::vector<double> m_measured;
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_lastNs = 0;
    double m_rate = kDefaultRateHz;
    long long m_sent = 0;
    std::vector<double> m_intervalsMs;
};

} // namespace loco
