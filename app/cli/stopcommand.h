// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco stop (docs/protocol.md); returns the exit code.
int runStop(const QStringList &arguments);

} // namespace loco::cli
