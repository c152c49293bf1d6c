// SPDX-License-Identifier: GPL-3.0-or-later
#include "setpointstreamer.h"

#include "cpg/cpg.h"
#include "robotclient.h"

#include <algorithm>
#include <cmath>

namespace loco {

SetpointStreamer::SetpointStreamer(QObject *parent) : QObject(parent)
{
    // A coarse timer may fire 5 % early or late; the robot's buffer is a
    // few periods deep, so keep the ticks as even as Qt can.
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SetpointStreamer::tick);
}

SetpointStreamer::~SetpointStreamer() = default;

bool SetpointStreamer::prepare(RobotClient *client, const Gait &gait, double rateHz)
{
    stop();
    m_client = client;
    m_rate = std::clamp(rateHz, 1.0, 500.0);
    m_cpg = makeCpg(gait.kind, gait.moduleCount, gait.parameters);
    m_measured.assign(static_cast<std::size_t>(std::max(0, gait.moduleCount)), 0.0);
    m_sent = 0;
    m_intervalsMs.clear();
    return m_cpg != nullptr && client != nullptr;
}

int SetpointStreamer::periodUs() const
{
    return static_cast<int>(std::lround(1e6 / m_rate));
}

void SetpointStreamer::start()
{
    if (!m_cpg || !m_client)
        return;
    m_cpg->reset();
    // A few setpoints ahead fill the robot's buffer, so a late tick here
    // is absorbed there instead of being an underrun; the gait then plays
    // that many periods behind this clock, a constant latency.
    for (int i = 0; i < kPrimedSetpoints; ++i) {
        m_cpg->step(1.0 / m_rate, m_measured);
        m_client->sendSetpoints(m_cpg->targets());
        ++m_sent;
    }
    m_clock.start();
    m_lastNs = 0;
    m_timer.start(std::max(1, static_cast<int>(std::lround(1000.0 / m_rate))));
}

void SetpointStreamer::stop()
{
    m_timer.stop();
}

void SetpointStreamer::noteTelemetry(const Telemetry &telemetry)
{
    for (const ModuleTelemetry &m : telemetry.modules)
        if (m.moduleId >= 1 && m.moduleId <= m_measured.size())
            m_measured[m.moduleId - 1u] = m.actual;
}

void SetpointStreamer::tick()
{
    if (!m_client || !m_cpg) {
        stop();
        return;
    }
    // Advance by the time that really passed: a late tick does not slow
    // the gait down.
    const qint64 now = m_clock.nsecsElapsed();
    const double dt = double(now - m_lastNs) * 1e-9;
    if (m_lastNs > 0)
        m_intervalsMs.push_back(dt * 1e3);
    m_lastNs = now;
    m_cpg->step(dt, m_measured);
    m_client->sendSetpoints(m_cpg->targets());
    ++m_sent;
}

} // namespace loco
