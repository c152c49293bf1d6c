// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "refinement.h"
#include "refinementrecord.h"

#include "gait/gait.h"
#include "hardware/trialrunner.h"

#include <QObject>
#include <QString>

namespace loco {

// A refinement whose trials run on a robot through a TrialRunner: each
// candidate gait is uploaded and run, its tracker's motion scored and
// appended to the record, then the next one starts. Never blocks; the
// caller's event loop drives it. Put-back prompts come from the runner
// (TrialRunner::putBackNeeded).
class RobotRefinement final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RobotRefinement)
public:
    // None is owned; all must outlive this. `record` already holds the
    // trials `refinement` has replayed.
    RobotRefinement(Refinement &refinement, RefinementRecord &record, TrialRunner &runner, const Gait &start,
                    const TrialSettings &settings, QObject *parent = nullptr);

    // Runs the remaining trials; finished() when the budget is spent.
    void start();
    // Cancels the trial under way (it is not recorded: a resume reruns it)
    // and ends with finished(true).
    void stop();
    bool isRunning() const { return m_running; }

Q_SIGNALS:
    // Trial `index` (0-based) is in the record.
    void trialRecorded(int index, double fitness, double dx);
    void finished(bool stopped);
    // A trial failed (the robot link, the tracker) or the record could not
    // be written; what was recorded so far stays.
    void failed(const QString &message);

private:
    void runNext();
    void onFinished(const TrialRecord &record);
    void onFailed(const QString &message);

    Refinement &m_refinement;
    RefinementRecord &m_record;
    TrialRunner &m_runner;
    Gait m_start;
    TrialSettings m_settings;
    std::vector<double> m_candidate;
    bool m_running = false;
    bool m_stopping = false;
};

} // namespace loco
