// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

class QCustomPlot;

namespace loco {

// Writes `plot` to `path` as PNG, SVG or PDF, chosen by the suffix (any
// case), at width × height pixels (0: the widget's size, or 800 × 500 for a
// plot that was never laid out). Written atomically. False for another
// suffix or when the file cannot be written.
bool exportPlot(QCustomPlot *plot, const QString &path, int width = 0, int height = 0);

} // namespace loco
