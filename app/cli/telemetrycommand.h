// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco telemetry (docs/protocol.md); returns the exit code.
int runTelemetry(const QStringList &arguments);

} // namespace loco::cli
