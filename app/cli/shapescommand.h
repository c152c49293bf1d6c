// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco shapes --modules N [--minutes M] [--failures single] [--seed S]
// --out DIR [--resume]`: searches robot shapes of up to N modules and a gait
// for each by successive halving (docs/shapes.md); DIR gets every
// scored shape's grid and gait, the ranking (CSV, JSON), an HTML gallery and
// the search's state, written after every scored shape. `--count N` prints
// how many shapes there are instead.
int runShapes(const QStringList &arguments);

} // namespace loco::cli
