// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"
#include "optim/failuretraining.h"

#include <QJsonObject>

#include <string>

namespace loco {

class LocomotionProblem;

// What a run's fitness values measure: the task and Eq. 4.1's weights, the
// simulated seconds, and with failure training how many scenarios each
// candidate is scored under and how their fitness is combined. A sum over
// 7 scenarios is about seven times one healthy run's fitness, so only runs
// that measure the same thing may share a plot axis. A run read from a file
// that does not say (a history CSV, a project of an older version) has no
// objective recorded.
struct RunObjective
{
    bool recorded = false;
    Task task = Task::Forward;
    FitnessWeights weights;
    double seconds = 10.0;
    bool training = false; // scored under failure scenarios, combined by `aggregate`
    FailureTraining::Aggregate aggregate = FailureTraining::Aggregate::Sum;
    int scenarios = 1;             // per candidate and iteration; 0: not known (all:K of a robot not at hand)
    std::string failures = "none"; // the training as written: "all:1", "worst:1:3", "scenarios:studio"

    static RunObjective of(const LocomotionProblem &problem);
    // From a checkpoint's "problem" object. all:K counts its scenarios only
    // with the robot's module count (0: not known).
    static RunObjective fromProblemIdentity(const QJsonObject &problem, int moduleCount = 0);

    // True when both values can be read on one axis: the same task, weights,
    // seconds and combination of the same number of scenarios (which ones
    // does not change the scale). Two runs without a record share one
    // "not recorded" axis.
    bool sameMeasure(const RunObjective &other) const;

    // As projects keep it; an empty object for a run without a record.
    QJsonObject toJson() const;
    // A missing or malformed object gives a run without a record.
    static RunObjective fromJson(const QJsonObject &object);

    bool operator==(const RunObjective &) const = default;
};

} // namespace loco
