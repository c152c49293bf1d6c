// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/optimizationrequest.h"
#include "repeatseries.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <string>

namespace loco {

class OptimizationJob;

// What a stopped run leaves for Continue: its whole state in memory (what a
// checkpoint file would hold, so the continued run ends exactly where an
// uninterrupted one would), the request and name it ran under, the robot it
// is of, where the plot draws it and, for repeats, the series as it stood
// when the repeat was stopped.
struct StoppedRun
{
    QJsonObject state;            // empty: the repeat had not finished an iteration and starts again
    OptimizationRequest request;  // what it ran with
    QString name;                 // the run's (a series': the series') name, as its gait is listed
    std::string organismHash;     // continues only on this robot
    int iterations = 0;           // done when it stopped
    int plotRun = -1;             // its series in the Progress plot
    std::optional<RepeatSeries> series; // the repeats, with this one and those after it still to run
    int plotSpread = -1;

    // What Continue needs of `job`, which has just stopped; `series` is the
    // series as it stood before this repeat. Nullopt for a single run
    // stopped before its first iteration: Start begins it again the same.
    static std::optional<StoppedRun> of(OptimizationJob &job, std::optional<RepeatSeries> series, QString name,
                                        std::string organismHash, int plotRun, int plotSpread);

    // The request that goes on with it: what it optimizes is its own (from
    // its state), budget and threads are `form`'s. `series` gets the series
    // to go on with (nullopt for a single run). Nullopt with the message
    // when its state does not make a request.
    std::optional<OptimizationRequest> continuation(const OptimizationRequest &form, std::optional<RepeatSeries> &series,
                                                    QString *error) const;
};

} // namespace loco
