// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco robot-info (docs/protocol.md); returns the exit code.
int runRobotInfo(const QStringList &arguments);

} // namespace loco::cli
