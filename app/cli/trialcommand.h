// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco trial (docs/pose-source.md, "Trials"); returns the exit code.
int runTrial(const QStringList &arguments);

} // namespace loco::cli
