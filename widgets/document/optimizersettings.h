// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"
#include "optim/optimizationrequest.h"
#include "physicscalibration.h"

#include <QJsonObject>
#include <QString>

#include <optional>

namespace loco {

// Everything the Optimizer dock shows, as document state: the request a run
// is asked (CPG, method and coefficients, task, budget, seed, threads,
// r_min, P'_E, failure training or the Failures dock's scenarios, and the
// physics and fitness weights the built-in wave plays with too), the
// repeats and the checkpoint file. Projects keep it exactly.
struct OptimizerSettings
{
    static constexpr int kMaxRepeats = 100;

    // A request as the studio starts one: the CLI's defaults, with CMA-ES's
    // structured starts as the studio offers them (kDefaultStructuredStarts).
    static OptimizationRequest studioRequest();

    OptimizationRequest request = studioRequest();
    int repeats = 1;          // runs with seeds S, S+1, ...; 1 for one run
    QString checkpointPath;   // "" for none
    // The calibration on a robot that last set the physics, if one did.
    std::optional<PhysicsCalibration> calibration;

    // The physics are the ones a calibration gave (none edited since).
    bool physicsCalibrated() const { return calibration && calibration->physics == request.sim; }

    // The settings for another robot opened in their place: the training
    // scenarios name the old robot's modules, so they go; the rest stays
    // what the user set up.
    OptimizerSettings forAnotherRobot() const;

    // The request's JSON (as run files and checkpoints record it) with
    // "repeats", "checkpoint" and, after a calibration, "calibration" beside its keys.
    QJsonObject toJson() const;
    // Missing keys keep their defaults (an empty object gives the defaults);
    // a bad value is an error naming its key, e.g. "sim.friction must be in
    // [0, 10]".
    static std::optional<OptimizerSettings> fromJson(const QJsonObject &object, QString *error = nullptr);

    bool operator==(const OptimizerSettings &) const = default;
};

} // namespace loco
