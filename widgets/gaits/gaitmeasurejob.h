// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/gaitresults.h"
#include "gait/gait.h"
#include "jobs/jobthread.h"
#include "organism/organism.h"

#include <QByteArray>
#include <QObject>

#include <vector>

namespace loco {

// Simulates gaits for the gait table in a background thread the job owns:
// each on the healthy robot (core's evaluate(): Δx, heading, fitness) and,
// when asked, under its scenarios (fitnessUnderFailures) and over a set of
// physics (measureRangeSpread), all over the
// gait's own duration with its own task, weights and physics. Reports each
// gait as soon as it is done, so a stop loses at most the gait in hand.
// Cancellable; the destructor cancels and joins. Signals arrive on the
// job's thread.
class GaitMeasureJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitMeasureJob)

public:
    struct Task
    {
        QByteArray key;                          // gaitKey(gait)
        Gait gait;                               // fits the job's organism
        bool healthy = true;                     // measure the healthy run
        std::vector<FailureScenario> scenarios;  // and these; none: skip
        std::vector<SimConfig> physics;          // and the spread over these; none: skip
    };

    GaitMeasureJob(Organism organism, std::vector<Task> tasks, int threads = 0, QObject *parent = nullptr);
    ~GaitMeasureJob() override;

    bool start(); // once; false if already started
    void cancel();
    void wait();
    bool isRunning() const { return m_worker.isRunning(); }
    const std::vector<Task> &tasks() const { return m_tasks; }

Q_SIGNALS:
    void healthyMeasured(const QByteArray &key, const loco::HealthyRun &run);
    void scenariosMeasured(const QByteArray &key, const std::vector<loco::FailureScenario> &scenarios,
                           const std::vector<double> &fitness);
    void spreadMeasured(const QByteArray &key, const loco::RangeSpreadResult &spread);
    void failed(const QByteArray &key, const QString &message); // that gait; the others go on
    void finished();  // every task done
    void cancelled();

private:
    void run();
    template <typename Post>
    bool measureAll(const Post &post);

    Organism m_organism;
    std::vector<Task> m_tasks;
    int m_threads;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
