// SPDX-License-Identifier: GPL-3.0-or-later
#include "stoppedrun.h"

#include "optimizationjob.h"

#include <utility>

namespace loco {

std::optional<StoppedRun> StoppedRun::of(OptimizationJob &job, std::optional<RepeatSeries> series, QString name,
                                         std::string organismHash, int plotRun, int plotSpread)
{
    StoppedRun run;
    if (!job.history().empty())
        run.state = job.checkpoint();
    if (run.state.isEmpty() && !series)
        return std::nullopt;
    run.request = job.settings();
    run.name = std::move(name);
    run.organismHash = std::move(organismHash);
    run.iterations = job.history().empty() ? 0 : job.history().back().iteration;
    run.plotRun = plotRun;
    run.series = std::move(series);
    run.plotSpread = plotSpread;
    return run;
}

std::optional<OptimizationRequest> StoppedRun::continuation(const OptimizationRequest &form,
                                                            std::optional<RepeatSeries> &series, QString *error) const
{
    series = this->series;
    OptimizationRequest next = request;
    if (series) {
        series->setBudgetAndThreads(form);
        next = series->next();
    } else {
        next.iterations = form.iterations;
        next.evaluations = form.evaluations;
        next.minutes = form.minutes;
        next.threads = form.threads;
    }
    if (state.isEmpty())
        return next; // the repeat begins again
    auto restored = OptimizationRequest::fromCheckpoint(state, next);
    if (!restored) {
        if (error)
            *error = restored.error().text();
        return std::nullopt;
    }
    return std::move(*restored);
}

} // namespace loco
