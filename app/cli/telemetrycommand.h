#pragma once

#include <QStringList>

namespace loco::cli {

// loco telemetry (docs/protocol.md); returns the exit code.
int runTelemetry(const QStringList &arguments);

} // namespace loco::cli
