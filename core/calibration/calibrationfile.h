// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibrationfit.h"
#include "calibrationrecording.h"

#include <QJsonObject>

#include <string>

namespace loco {

// The physics file a calibration writes (docs/calibration.md, "Output"):
// every SimConfig key with the fitted values, so that any verb takes it as
// --sim-config, plus a "calibration" block that those verbs skip: robot,
// date, recording hash, the fitted parameters with their determined
// ranges, per-module residuals and the whole-body Δx before and after.
QJsonObject calibrationFileJson(const CalibrationFit &fit, const CalibrationRecording &recording);
// The "calibration" block alone.
QJsonObject calibrationBlockJson(const CalibrationFit &fit, const CalibrationRecording &recording);
// The fit report for a terminal.
std::string calibrationReportText(const CalibrationFit &fit, const CalibrationRecording &recording);

} // namespace loco
