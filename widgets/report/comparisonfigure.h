// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Figs. 4.8–4.10: box plots of the best fitness so far per evaluation bin,
// one box per method side by side (light boxes: the method had already
// finished, its final results), and the methods' median curves.

#include "experiment/analysiscomparison.h"

class QCustomPlot;

namespace loco {

void drawComparisonBoxes(QCustomPlot *plot, const ComparisonGroup &group);
void drawComparisonMedians(QCustomPlot *plot, const ComparisonGroup &group);

} // namespace loco
