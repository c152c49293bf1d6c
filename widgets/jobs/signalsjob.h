// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"
#include "sim/trajectory.h"
#include "jobthread.h"

#include <QObject>
#include <QString>


namespace loco {

// Simulates one gait with SimOptions::record in a background thread the job
// owns and hands over the trajectory. Cancellable (the simulator's observer
// stops the run); the destructor cancels and joins. Signals arrive on the
// job's thread.
class SignalsJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SignalsJob)

public:
    SignalsJob(Organism organism, Gait gait, FailureScenario failures, double seconds, QObject *parent = nullptr);
    ~SignalsJob() override;

    bool start();   // once; false if already started or the gait does not fit
    void cancel();
    void wait();
    bool isRunning() const { return m_worker.isRunning(); }

    const Trajectory &trajectory() const { return m_trajectory; } // after finished()
    const Gait &gait() const { return m_gait; }
    const FailureScenario &failures() const { return m_failures; }
    // Why the plausibility guard stopped the run early; empty if it did not.
    const QString &problem() const { return m_problem; }

Q_SIGNALS:
    void progress(double fraction);
    void finished();
    void cancelled();
    void failed(const QString &message);

private:
    void run();

    Organism m_organism;
    Gait m_gait;
    FailureScenario m_failures;
    double m_seconds;
    Trajectory m_trajectory;
    QString m_problem;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
