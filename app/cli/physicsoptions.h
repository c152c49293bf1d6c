// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QJsonObject>
#include <QList>
#include <QString>

#include <optional>
#include <string>

namespace loco::cli {

// The physics and fitness options `optimize` and `simulate` share:
// --friction, --torque, --gain, --dt, --solver, --weights A,B, --sim-config FILE
// (a JSON SimConfig with the keys a gait's "sim_config" records) and
// --physics-ranges FILE (docs/physics-ranges.md).
QList<QCommandLineOption> physicsOptions();

// The option that sets a request or SimConfig key ("sim.friction" ->
// "--friction"), or the key itself when no option sets it alone.
QString optionForKey(const std::string &key);

// Reads a --sim-config FILE on top of `config` (a file with a few keys
// changes only those). Prints the problem, naming the file, and returns
// false on bad input.
bool loadSimConfigOption(const QString &path, SimConfig &config);

// The physics and weights the options give, on top of `config` and
// `weights`: --sim-config first, then the single options. Prints the
// problem (naming the option or file, and the allowed range) and returns
// false on bad input.
bool applyPhysicsOptions(const QCommandLineParser &parser, const QString &verb, SimConfig &config,
                         FitnessWeights &weights);

// The --physics-ranges FILE, when given, into `ranges`. Prints the problem
// as FILE:LINE:COL and returns false on bad input.
bool applyPhysicsRangesOption(const QCommandLineParser &parser, std::optional<PhysicsRanges> &ranges);

} // namespace loco::cli
