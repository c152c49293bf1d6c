// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/trialrunner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>

#include <optional>

namespace loco::cli {

// A stretch of a trial to measure on its own (loco trial --window FROM:TO,
// in seconds of gait): what a failure study needs, the robot's motion in
// the seconds after a module broke.
struct TrialWindow
{
    double from = 0;
    double to = 0;
};

// Parses "FROM:TO" (0 <= FROM < TO <= seconds); nullopt after printing a usage error.
std::optional<TrialWindow> parseTrialWindow(const QString &text, double seconds, const QString &verb);

// {"from", "to", "dx", "dy", "dheading", "samples"} of the trial's poses in
// that window, or {"from", "to", "error"} when the tracker did not cover it.
QJsonObject trialWindowJson(const TrialRecord &record, const TrialWindow &window);

// The robot's own diagnoses as its telemetry showed them: for each module,
// every change of its diagnosed fault (stuck, limp, weak, or back to none)
// in gait time, [{"t", "module", "fault"}].
QJsonArray diagnosedFaultsJson(const TrialRecord &record);

} // namespace loco::cli
