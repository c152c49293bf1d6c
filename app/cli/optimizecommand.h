// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco optimize ROBOT --cpg K --method M ...`: tunes a CPG, with progress,
// checkpoints (resumable bit-identically) and the best gait as output.
int runOptimize(const QStringList &arguments);

} // namespace loco::cli
