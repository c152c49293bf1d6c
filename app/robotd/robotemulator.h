// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failschedule.h"
#include "faultinjector.h"
#include "posetracker.h"
#include "refusallog.h"

#include "hardware/framedecoder.h"
#include "hardware/linklistener.h"
#include "hardware/robotsession.h"
#include "sim/robotplant.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <map>
#include <memory>

namespace loco {

class Transport;

// loco-robotd's engine: links in, RobotSession for the protocol, a robot
// plant (ODE or MuJoCo, with a profile's servo effects) stepped in real time
// for the hinge angles, telemetry out.
class RobotEmulator final : public QObject
{
    Q_OBJECT
public:
    RobotEmulator(RobotIdentity identity, std::unique_ptr<RobotPlant> plant, const FaultSettings &faults,
                  bool verbose, QObject *parent = nullptr);

    Result<void> listen(const LinkUrl &url);
    QString boundUrl() const { return m_listener.boundUrl(); }
    // The overhead camera's view of the body (docs/pose-source.md); none by default.
    void setTracker(PoseTracker *tracker) { m_tracker = tracker; }
    // Robot time runs `factor` times wall time (studies; before listen()).
    void setTimeScale(double factor) { m_timeScale = factor; }
    // Failures that strike the body into each motion (--fail-at).
    void setFailSchedule(const FailSchedule &schedule) { m_schedule = schedule; }

private:
    struct Peer
    {
        QPointer<Transport> transport;
        FrameDecoder decoder;
        long long received = 0;
    };

    void accept(Transport *transport);
    void drop(int id, const QString &reason);
    void onBytes(int id, const QByteArray &bytes);
    void process(int id, const DecodeEvent &event);
    void send(int id, const Frame &frame);
    void write(int id, const std::vector<std::uint8_t> &bytes);
    void tick();
    // Runs the physics steps due by robot time `now` (the catch-up bounded).
    void stepTo(std::uint64_t now);
    void warnDroppedTime();
    // Robot time: what the protocol, the physics and the tracker count in.
    std::uint64_t nowUs() const
    {
        return m_timeScale == 1 ? wallUs() : std::uint64_t(double(m_clock.nsecsElapsed()) * m_timeScale / 1000);
    }
    // Wall time: what the log's rate limits count in (they are for a person reading it).
    std::uint64_t wallUs() const { return std::uint64_t(m_clock.nsecsElapsed() / 1000); }
    void log(const QString &line) const;

    RobotSession m_session;
    std::unique_ptr<RobotPlant> m_plant;
    FaultInjector m_faults;
    bool m_verbose;
    RefusalLog m_refusals;
    LinkListener m_listener;
    std::map<int, std::unique_ptr<Peer>> m_peers;
    int m_nextPeer = 1;
    bool m_cutDone = false;
    QElapsedTimer m_clock;
    QTimer m_timer;
    long long m_stepsDone = 0;
    long long m_droppedSteps = 0;        // steps skipped because the machine fell behind
    std::uint64_t m_lastDropWarningUs = 0;
    PoseTracker *m_tracker = nullptr;
    double m_timeScale = 1;
    RobotState m_lastState = RobotState::Idle;
    std::size_t m_loggedSwitches = 0; // of the session's gait switches
    std::string m_lastGait;
    FailureScenario m_lastFailures;

    // --fail-at: the plant's failures are the session's (set-failed) with
    // what the schedule struck over them.
    void applyFailures(std::uint64_t robotUs);
    FailSchedule m_schedule;
    bool m_inMotion = false;
};

} // namespace loco
