// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/optimizationrun.h"
#include "optim/progressrecord.h"

#include <QCoreApplication>
#include <QString>

namespace loco {

class RepeatSeries;

// What the Optimizer dock's progress bar and status say about a run, in
// the language of the moment.
class RunStatusText
{
    Q_DECLARE_TR_FUNCTIONS(RunStatusText)

public:
    // "< 1 s", "42 s", "3 min 5 s", "2 h 10 min"
    static QString duration(double seconds);
    // The progress bar's: "Run 2 of 5 · Iteration 7 of 30 · 1 min 3 s left".
    static QString progress(const ProgressRecord &record, const RunBudget &budget, const RepeatSeries *series);
    // The status while it runs: best, mean, evaluations, time.
    static QString running(const ProgressRecord &record);
    // A single run's end. `continuable`: Continue can go on with it;
    // `updated`: its gait replaced the one its stop had added.
    static QString runEnded(bool completed, bool continuable, bool updated, double bestFitness, int iterations,
                            long long evaluations, const QString &name);
    // A series' end, with its summary (RepeatSeries::summary()).
    static QString seriesEnded(bool completed, bool continuable, bool updated, const QString &name,
                               const QString &summary);
};

} // namespace loco
