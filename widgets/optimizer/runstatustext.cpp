// SPDX-License-Identifier: GPL-3.0-or-later
#include "runstatustext.h"

#include "repeatseries.h"

#include <algorithm>
#include <climits>
#include <cmath>

namespace loco {

QString RunStatusText::duration(double seconds)
{
    const long long s = std::llround(std::max(0.0, seconds));
    if (s < 1)
        return tr("< 1 s");
    if (s < 60)
        return tr("%1 s").arg(s);
    if (s < 3600)
        return tr("%1 min %2 s").arg(s / 60).arg(s % 60);
    return tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

QString RunStatusText::progress(const ProgressRecord &record, const RunBudget &budget, const RepeatSeries *series)
{
    QString text = budget.iterations > 0
                       ? tr("Iteration %1 of %2").arg(record.iteration).arg(budget.iterations)
                       : tr("%1 of %n true evaluation(s)", nullptr, static_cast<int>(std::min<long long>(budget.evaluations, INT_MAX)))
                             .arg(record.trueEvaluations);
    if (record.remainingSeconds > 0)
        text += tr(" · %1 left").arg(duration(record.remainingSeconds));
    if (series)
        text = tr("Run %1 of %2 · %3").arg(series->finishedCount() + 1).arg(series->count()).arg(text);
    return text;
}

QString RunStatusText::running(const ProgressRecord &record)
{
    return tr("Best %1 · mean %2 · evaluations: %3 true, %4 estimated · %5")
        .arg(record.bestFitness, 0, 'g', 5)
        .arg(record.meanFitness, 0, 'g', 5)
        .arg(record.trueEvaluations)
        .arg(record.estimatedEvaluations)
        .arg(duration(record.elapsedSeconds));
}

QString RunStatusText::runEnded(bool completed, bool continuable, bool updated, double bestFitness, int iterations,
                                long long evaluations, const QString &name)
{
    const QString summary = tr("best fitness %1 after %n iteration(s) (true evaluations: %2)", nullptr, iterations)
                                .arg(bestFitness, 0, 'g', 6)
                                .arg(evaluations);
    const QString result = updated ? tr("“%1” updated").arg(name) : tr("added as “%1”").arg(name);
    return completed     ? tr("Finished: %1; %2.").arg(summary, result)
           : continuable ? tr("Stopped: %1; %2. Continue goes on from here.").arg(summary, result)
                         : tr("Stopped: %1; %2.").arg(summary, result);
}

QString RunStatusText::seriesEnded(bool completed, bool continuable, bool updated, const QString &name,
                                   const QString &summary)
{
    const QString result = updated ? tr("the best run's gait was updated") : tr("the best run's gait was added");
    return completed     ? tr("Finished %1: %2; %3.").arg(name, summary, result)
           : continuable ? tr("Stopped %1: %2; %3. Continue goes on from here.").arg(name, summary, result)
                         : tr("Stopped %1: %2; %3.").arg(name, summary, result);
}

} // namespace loco
