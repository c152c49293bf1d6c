// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/runobjective.h"
#include "gait/gait.h"
#include "optim/optimizationrun.h"
#include "optim/progressrecord.h"
#include "optim/optimizationrequest.h"
#include "optim/threadpriority.h"

#include <QObject>
#include <QString>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace loco {

// One optimization running on its own thread, one iteration at a time, so
// it can pause between iterations (the run stays alive), stop after the
// iteration in flight, and checkpoint. The worker never touches the GUI: it
// posts its results to this object's thread, where the signals are emitted,
// so receivers are called in the GUI thread and nothing arrives after the
// job is destroyed. The destructor stops and joins (waits for at most the
// iteration in flight).
class OptimizationJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(OptimizationJob)

public:
    enum class State { Ready, Running, Pausing, Paused, Stopping, Finished };
    Q_ENUM(State)

    // Builds the run; check isValid() (errorString() says what is wrong).
    OptimizationJob(const Organism &organism, const OptimizationRequest &settings, QObject *parent = nullptr);
    ~OptimizationJob() override;

    bool isValid() const { return m_run != nullptr; }
    QString errorString() const { return m_error; }
    const OptimizationRequest &settings() const { return m_settings; }
    QString settingsText() const { return m_settingsText; }
    // What the run's fitness measures (for the plot's axes and the run's record).
    const RunObjective &objective() const { return m_objective; }
    State state() const { return m_state; }

    // Before start(): save the whole state here after every iteration (so a
    // pause, a stop or a crash leaves a file to resume from).
    void setCheckpointPath(const QString &path);
    // Before start(): how the evaluating threads are scheduled (default
    // Background, so the GUI and the live view stay smooth).
    void setThreadPriority(ThreadPriority priority) { m_priority = priority; }
    ThreadPriority threadPriority() const { return m_priority; }
    QString checkpointPath() const { return m_checkpointPath; }
    // Before start(): continue a run saved by a checkpoint of the same
    // problem; false with a message (and nothing changed) otherwise.
    bool restoreCheckpoint(const QString &path, QString *error = nullptr);
    // The same from a state in memory (what checkpoint() gave a stopped job).
    bool restoreState(const QJsonObject &state, QString *error = nullptr);
    // Once finished: the run's whole state, as a checkpoint file holds it,
    // from which another job continues it exactly; empty before then.
    QJsonObject checkpoint();

    // What the GUI thread has seen so far (restored history included).
    const std::vector<ProgressRecord> &history() const { return m_history; }
    // The best gait so far (after the run: with its final provenance).
    const std::optional<Gait> &bestGait() const { return m_best; }

public Q_SLOTS:
    bool start();   // false when invalid or already started
    void pause();   // holds after the iteration in flight; paused() then
    void resume();
    void stop();    // ends after the iteration in flight; finished(false) then

Q_SIGNALS:
    void progress(const loco::ProgressRecord &record);
    void bestImproved(const loco::Gait &gait);
    void paused();
    void resumed();
    void stateChanged(loco::OptimizationJob::State state);
    void failed(const QString &message); // followed by finished(false)
    void finished(bool completed);       // completed: the budget was reached

private:
    void work();
    bool holdOrContinue();   // worker: between iterations; false to stop
    void setState(State state);

    OptimizationRequest m_settings;
    std::unique_ptr<OptimizationRun> m_run; // the worker's while it runs
    QString m_error;
    QString m_settingsText;
    RunObjective m_objective;
    QString m_checkpointPath;
    ThreadPriority m_priority = ThreadPriority::Background;
    State m_state = State::Ready;
    std::vector<ProgressRecord> m_history;
    std::optional<Gait> m_best;

    std::thread m_thread;
    std::mutex m_mutex;                 // guards the three below
    std::condition_variable m_wake;
    bool m_pauseRequested = false;
    bool m_stopRequested = false;
    int m_pauseEpoch = 0;               // tells a stale "paused" from a current one
};

} // namespace loco
