// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "sim/failurescenario.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace loco {

// The gait on the healthy robot over its own duration, as core's evaluate()
// scores it with the gait's task, weights and physics.
struct HealthyRun
{
    double dx = 0;          // m, mean over modules
    double dy = 0;          // m
    double heading = 0;     // rad, counter-clockwise positive
    double fitness = 0;     // Eq. 4.1 (or the gait's task), module lengths
    bool unstable = false;  // the plausibility guard stopped it (fitness is kUnstableFitness)
    bool operator==(const HealthyRun &) const = default;
};

// The gait's fitness under each of a set of failure scenarios, over its own
// duration: the scenarios it was trained on, or those of the failure map it
// was last evaluated on.
struct ScenarioFitness
{
    enum class Source { Training, FailureMap };

    Source source = Source::Training;
    std::vector<FailureScenario> scenarios;
    std::vector<double> fitness; // one per scenario

    double worst() const;        // the lowest; NaN without scenarios
    double mean() const;         // NaN without scenarios
    int worstIndex() const;      // -1 without scenarios
    bool operator==(const ScenarioFitness &) const = default;
};

// The gait under the k physics the Optimizer dock's ranges draw (with the
// request's seed, around the gait's own physics), over its own duration:
// how far it goes on a robot that differs (docs/physics-ranges.md). Worst
// is along the gait's task direction, as `loco simulate --physics-ranges`.
struct RangeSpreadResult
{
    std::vector<SimConfig> physics; // what it was measured under
    double meanDx = 0, worstDx = 0; // m
    double meanFitness = 0, worstFitness = 0;
    bool operator==(const RangeSpreadResult &) const = default;
};

// What a real robot did with the gait, as the user measured it after a run
// (the robot reports its hinges, not where it went).
struct RobotResult
{
    double dx = 0;          // m, along the robot's forward axis
    bool operator==(const RobotResult &) const = default;
};

// Everything the studio knows about one gait beyond the gait itself. The
// simulated parts are a cache: they follow from the gait and the version
// that computed them (`tool`), so they change without an undo step and are
// computed again when missing or made by another version. The robot's
// result is a measurement: it changes only through SetRobotResultCommand.
struct GaitResults
{
    QString tool;                             // the version that simulated them
    std::optional<HealthyRun> healthy;
    std::optional<ScenarioFitness> scenarios;
    std::optional<RobotResult> robot;
    // Not saved in projects: measured again for the ranges of the moment.
    std::optional<RangeSpreadResult> spread;

    bool isEmpty() const { return !healthy && !scenarios && !robot && !spread; }
    bool operator==(const GaitResults &) const = default;
};

// This build's name for `GaitResults::tool`.
QString resultsTool();

// Identifies a gait's content (every field, the way gaitToJson writes it):
// equal gaits share their results wherever they are listed. Not stored: a
// project keeps each gait's results beside it.
QByteArray gaitKey(const Gait &gait);

// JSON of the project file (docs/project-format.md, "gait results").
QJsonObject gaitResultsToJson(const GaitResults &results);
// Errors name the member; scenarios are checked against `moduleCount`.
std::optional<GaitResults> gaitResultsFromJson(const QJsonObject &object, int moduleCount, QString *error);

} // namespace loco
