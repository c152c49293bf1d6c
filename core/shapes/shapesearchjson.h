// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shapesearch.h"

#include <QJsonObject>
#include <QJsonValue>

#include <string>
#include <utility>
#include <vector>

namespace loco {

// The JSON forms a shape search writes (its state, and the ranking files).
inline constexpr const char *kShapeSearchFormat = "locostudio-shape-search";
inline constexpr int kShapeSearchVersion = 1;

// What makes a search this search: every setting but its limits (a resumed
// search may be given more evaluations or minutes).
QJsonObject shapeSearchSettingsToJson(const ShapeSearchSettings &settings);
QJsonObject shapeSearchLimitsToJson(const ShapeSearchSettings &settings);

// One shape with its score at each budget level it reached; the checkpoint
// only with `withCheckpoint` (the state has it, a ranking does not).
QJsonObject shapeResultToJson(const ShapeResult &shape, const std::vector<double> &levelScores,
                              bool withCheckpoint = true);
Result<std::pair<ShapeResult, std::vector<double>>> shapeResultFromJson(const QJsonObject &object);

// A JSON value as compact text, for messages.
std::string jsonText(const QJsonValue &value);

} // namespace loco
