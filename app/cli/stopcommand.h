#pragma once

#include <QStringList>

namespace loco::cli {

// loco stop (docs/protocol.md); returns the exit code.
int runStop(const QStringList &arguments);

} // namespace loco::cli
