// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco calibrate --to URL --out CAL.json | --from-recording FILE --robot GRID --out CAL.json
int runCalibrate(const QStringList &arguments);

} // namespace loco::cli
