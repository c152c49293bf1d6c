// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco bench sim [--json] [--quick]`: simulation speed against a bare ODE
// loop, two-thread scaling and offscreen render speed, measured in one run.
int runBench(const QStringList &arguments);

} // namespace loco::cli
