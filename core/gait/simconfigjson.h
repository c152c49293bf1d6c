// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "sim/simconfig.h"

#include <QJsonObject>


namespace loco {

// SimConfig ↔ JSON object with one member per field; missing members keep
// their defaults, a member of the wrong type is an error (of no file:
// "sim_config.dt must be a number").
QJsonObject simConfigToJson(const SimConfig &config);
Result<SimConfig> simConfigFromJson(const QJsonObject &object);

} // namespace loco
