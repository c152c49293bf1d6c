// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QJsonObject>

#include <cstdint>
#include <string>
#include <vector>

namespace loco {

// How a gait was refined on a robot in a few trials (docs/refinement.md):
// what ran, on which robot, from which gait, and what every trial measured.
// A gait file's "refinement" block.
struct RefinementSummary
{
    struct Trial
    {
        double fitness = 0;  // the task fitness the robot's tracker measured
        double dx = 0;       // m
        bool operator==(const Trial &) const = default;
    };

    std::string method;           // "cmaes", "bobyqa", "lipo"
    std::uint64_t seed = 1;
    std::string parameterSet;     // "all", "shared-frequency"
    double step = 0.1;            // fraction of each range
    double seconds = 10.0;        // of each trial
    std::string robot;            // "tcp://…" or "emulate mujoco profile worn-snake5"
    std::string startGaitHash;    // SHA-256 of the start gait's file text
    int bestTrial = 0;            // index into trials: the gait's parameters are that trial's
    std::vector<Trial> trials;    // in order; trial 0 is the start gait itself
    bool operator==(const RefinementSummary &) const = default;
};

QJsonObject refinementToJson(const RefinementSummary &summary);
// Errors name the key (no file: the gait reader adds it).
Result<RefinementSummary> refinementFromJson(const QJsonObject &object);

} // namespace loco
