// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco push (docs/protocol.md); returns the exit code.
int runPush(const QStringList &arguments);

} // namespace loco::cli
