// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco export urdf|mjcf ROBOT [--out FILE]` and
// `loco export c GAIT [--robot ROBOT] [--out FILE]`: the organism as URDF or
// as a MuJoCo model, a gait's CPG as self-contained C99 (docs/export.md);
// stdout without --out.
int runExport(const QStringList &arguments);

} // namespace loco::cli
