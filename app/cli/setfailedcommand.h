// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco set-failed (docs/protocol.md); returns the exit code.
int runSetFailed(const QStringList &arguments);

} // namespace loco::cli
