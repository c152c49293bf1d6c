// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco render ROBOT --gait G [--seconds S] [--fps N] --out DIR`: numbered
// PNG frames of the simulation, drawn offscreen with OSMesa.
int runRender(const QStringList &arguments);

} // namespace loco::cli
