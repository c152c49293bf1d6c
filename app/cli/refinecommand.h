// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco refine (docs/refinement.md); returns the exit code.
int runRefine(const QStringList &arguments);

} // namespace loco::cli
