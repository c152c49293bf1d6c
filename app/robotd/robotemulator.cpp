// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotemulator.h"

#include "hardware/transport.h"

#include <cmath>
#include <cstdio>

namespace loco {

namespace {

// How far, in wall time, the body may fall behind and still catch up in
// one burst; beyond it the emulator drops robot time rather than spiral (a
// heavy robot on a slow machine). Half a second rides out a busy machine's
// stalls (with a fifth, 0.3 s stalls dropped time, a gap no calibration
// replay can fill, and the fitted gain came out 4 % low) and stays below
// the watchdog's second, so heartbeats queued during a stall still count.
constexpr double kCatchUpWallSeconds = 0.5;

} // namespace

RobotEmulator::RobotEmulator(RobotIdentity identity, std::unique_ptr<RobotPlant> plant, const FaultSettings &faults,
                             bool verbose, QObject *parent)
    : QObject(parent), m_session(identity), m_plant(std::move(plant)),
      m_faults(faults), m_verbose(verbose),
      m_refusals([this](const std::string &line) { log(QString::fromStdString(line)); })
{
    m_plant->setFailures(identity.failuresAtStart);
    m_session.setFailures(identity.failuresAtStart);
    m_lastFailures = identity.failuresAtStart;
    connect(&m_listener, &LinkListener::newTransport, this, &RobotEmulator::accept);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &RobotEmulator::tick);
}

Result<void> RobotEmulator::listen(const LinkUrl &url)
{
    if (auto listening = m_listener.listen(url); !listening)
        return listening;
    m_clock.start();
    // Twice per physics step of robot time, at least once a millisecond.
    m_timer.start(std::max(1, int(m_plant->dt() * 1000 / 2 / m_timeScale)));
    return success();
}

void RobotEmulator::log(const QString &line) const
{
    if (m_verbose)
        std::fprintf(stderr, "loco-robotd: %s\n", qPrintable(line));
}

void RobotEmulator::accept(Transport *transport)
{
    const int id = m_nextPeer++;
    auto peer = std::make_unique<Peer>();
    peer->transport = transport;
    m_peers[id] = std::move(peer);
    m_session.peerConnected(id);
    log(QStringLiteral("peer %1 connected from %2").arg(id).arg(transport->peerName()));
    connect(transport, &Transport::received, this, [this, id](const QByteArray &bytes) { onBytes(id, bytes); });
    connect(transport, &Transport::closed, this, [this, id](const QString &reason) { drop(id, reason); });
}

void RobotEmulator::drop(int id, const QString &reason)
{
    const auto it = m_peers.find(id);
    if (it == m_peers.end())
        return;
    if (it->second->transport) {
        it->second->transport->disconnect(this);
        it->second->transport->close();
        it->second->transport->deleteLater();
    }
    m_peers.erase(it);
    m_session.peerDisconnected(id, nowUs());
    m_refusals.peerGone(id, wallUs());
    log(QStringLiteral("peer %1 gone: %2").arg(id).arg(reason));
}

void RobotEmulator::onBytes(int id, const QByteArray &bytes)
{
    const auto it = m_peers.find(id);
    if (it == m_peers.end())
        return;
    Peer &peer = *it->second;
    qsizetype usable = bytes.size();
    bool cut = false;
    const long long limit = m_faults.settings().disconnectAfter;
    if (limit > 0 && !m_cutDone && peer.received + usable >= limit) {
        usable = static_cast<qsizetype>(limit - peer.received);
        cut = true;
    }
    peer.received += usable;
    const auto events = peer.decoder.feed(
        std::span(reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(usable)));
    for (const DecodeEvent &e : events) {
        if (!m_faults.active() || !e.ok) {
            process(id, e);
            continue;
        }
        switch (m_faults.decide()) {
        case FaultInjector::Action::Pass: process(id, e); break;
        case FaultInjector::Action::Drop: break;
        case FaultInjector::Action::Corrupt: {
            // Damage the frame as the wire would and decode it again.
            std::vector<std::uint8_t> raw = encodeFrame(e.frame);
            m_faults.damage(raw);
            FrameDecoder fresh;
            for (const DecodeEvent &d : fresh.feed(raw))
                process(id, d);
            break;
        }
        case FaultInjector::Action::Delay:
            QTimer::singleShot(m_faults.settings().delayMs, this, [this, id, e] {
                if (m_peers.count(id))
                    process(id, e);
            });
            break;
        }
        if (!m_peers.count(id))
            return;
    }
    if (cut) {
        m_cutDone = true;
        drop(id, QStringLiteral("fault injection: cut after %1 bytes").arg(limit));
    }
}

void RobotEmulator::process(int id, const DecodeEvent &event)
{
    if (!event.ok)
        log(QStringLiteral("peer %1: damaged frame").arg(id));
    // The body first catches up to the present, so that a message acts at
    // the robot time it carries: a start handled after a stalled tick would
    // otherwise be followed by steps stamped before it, and a --fail-at
    // clock begun on the first of them struck seconds early at --time-scale 20.
    const std::uint64_t now = nowUs();
    stepTo(now);
    const std::vector<Frame> replies = m_session.handle(id, event, now);
    if (m_session.takeResetRequest()) {
        // Before the ack leaves: whoever reads it finds the body at rest.
        m_plant->reset();
        const PlantPose pose = m_plant->pose();
        log(QStringLiteral("reset by peer %1: body back at its rest pose, centre %2 %3 m")
                .arg(id)
                .arg(pose.x, 0, 'f', 4)
                .arg(pose.y, 0, 'f', 4));
    }
    for (const Frame &reply : replies)
        send(id, reply);
    for (const SecurityEvent &refused : m_session.takeSecurityEvents())
        m_refusals.refused(refused, wallUs());
    if (m_session.gaitHash() != m_lastGait) {
        m_lastGait = m_session.gaitHash();
        log(QStringLiteral("gait committed %1").arg(QString::fromStdString(m_lastGait)));
    }
}

void RobotEmulator::send(int id, const Frame &frame)
{
    std::vector<std::uint8_t> bytes = encodeFrame(frame);
    switch (m_faults.decide()) {
    case FaultInjector::Action::Pass: write(id, bytes); break;
    case FaultInjector::Action::Drop: break;
    case FaultInjector::Action::Corrupt:
        m_faults.damage(bytes);
        write(id, bytes);
        break;
    case FaultInjector::Action::Delay:
        QTimer::singleShot(m_faults.settings().delayMs, this, [this, id, bytes] { write(id, bytes); });
        break;
    }
}

void RobotEmulator::write(int id, const std::vector<std::uint8_t> &bytes)
{
    const auto it = m_peers.find(id);
    if (it == m_peers.end() || !it->second->transport)
        return;
    it->second->transport->write(
        QByteArray(reinterpret_cast<const char *>(bytes.data()), static_cast<qsizetype>(bytes.size())));
}

void RobotEmulator::stepTo(std::uint64_t now)
{
    const double dt = m_plant->dt();
    const long long due = static_cast<long long>(double(now) * 1e-6 / dt);
    const long long catchUp = static_cast<long long>(std::ceil(kCatchUpWallSeconds * m_timeScale / dt));
    if (due - m_stepsDone > catchUp) {
        m_droppedSteps += due - catchUp - m_stepsDone;
        m_stepsDone = due - catchUp;
        warnDroppedTime();
    }
    if (m_schedule.empty())
        applyFailures(now); // set-failed between steps; with a schedule the steps do it
    for (; m_stepsDone < due; ++m_stepsDone) {
        const std::uint64_t t = std::uint64_t(double(m_stepsDone + 1) * dt * 1e6);
        if (!m_schedule.empty())
            applyFailures(t);
        const std::vector<double> &cmd = m_session.control(t, dt, m_plant->angles(), m_plant->rates());
        m_plant->step(cmd);
        if (m_tracker && m_tracker->due(t))
            m_tracker->publish(t, m_plant->pose());
        // Telemetry is sampled on the robot's clock, like the tracker's
        // poses: after a stalled tick the steps run in a burst, and one
        // sample at its end would leave a gap that a calibration replay
        // fills with a held command (the fitted gain 14 % off under 0.15 s stalls).
        for (const auto &[peer, frame] : m_session.telemetryDue(t))
            send(peer, frame);
    }
}

void RobotEmulator::warnDroppedTime()
{
    // Even with --quiet: a study whose robot skips time measures nothing
    // (a ten-module robot lying flat costs ODE's exact stepper about 1.6 ms a
    // step here, so it cannot run at --time-scale 20).
    const std::uint64_t wall = wallUs();
    if (m_lastDropWarningUs != 0 && wall < m_lastDropWarningUs + 10'000'000)
        return;
    m_lastDropWarningUs = wall;
    std::fprintf(stderr,
                 "loco-robotd: warning: this machine cannot step the robot at %g times real time: %.1f s of robot "
                 "time dropped so far (lower --time-scale)\n",
                 m_timeScale, double(m_droppedSteps) * m_plant->dt());
}

void RobotEmulator::tick()
{
    const std::uint64_t now = nowUs();
    stepTo(now);
    if (m_session.state() != m_lastState) {
        // Where the body is, as a tracker would see it: the log's record of
        // how far a gait took it.
        const PlantPose pose = m_plant->pose();
        log(QStringLiteral("state %1 (stop reason %2), centre %3 %4 m, heading %5 rad")
                .arg(QLatin1String(robotStateName(m_session.state()).data()),
                     QLatin1String(stopReasonName(m_session.stopReason()).data()))
                .arg(pose.x, 0, 'f', 4)
                .arg(pose.y, 0, 'f', 4)
                .arg(pose.heading, 0, 'f', 4));
        m_lastState = m_session.state();
    }
    // Gait library switches, for the robot's log (a new motion starts its list again).
    const std::vector<GaitSwitched> &switches = m_session.switches();
    if (switches.size() < m_loggedSwitches)
        m_loggedSwitches = 0;
    for (; m_loggedSwitches < switches.size(); ++m_loggedSwitches) {
        const GaitSwitched &g = switches[m_loggedSwitches];
        log(QStringLiteral("gait switch at robot time %1 s: %2")
                .arg(double(g.robotTimeUs) * 1e-6, 0, 'f', 3)
                .arg(QString::fromStdString(g.note)));
    }
    m_refusals.flush(wallUs());
}

void RobotEmulator::applyFailures(std::uint64_t robotUs)
{
    const RobotState state = m_session.state();
    const bool moving = state == RobotState::Running || state == RobotState::Streaming;
    if (moving && !m_inMotion)
        m_schedule.motionStarted(robotUs);
    m_inMotion = moving;
    if (moving) {
        for (const TimedFailure *struck : m_schedule.advance(robotUs))
            log(QStringLiteral("fail-at %1 s struck at robot time %2 s: '%3'")
                    .arg(struck->atSeconds)
                    .arg(double(robotUs) * 1e-6, 0, 'f', 3)
                    .arg(QString::fromStdString(struck->failures.toString())));
    }
    const FailureScenario now = FailSchedule::combine(m_session.failures(), m_schedule.struck());
    if (now == m_lastFailures)
        return;
    m_lastFailures = now;
    m_plant->setFailures(m_lastFailures);
    log(QStringLiteral("failures now '%1'").arg(QString::fromStdString(m_lastFailures.toString())));
}

} // namespace loco
