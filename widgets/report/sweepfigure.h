// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Figs. 4.5–4.7: one series of a parameter sweep — mean best fitness (left
// axis, ± one standard deviation), Welch p-value and relative time (right axis).

#include "experiment/analysissweep.h"

class QCustomPlot;

namespace loco {

// Draws the rows of `series` (a SweepRow::series value) of `sweep`.
void drawSweepFigure(QCustomPlot *plot, const AnalysisSweep &sweep, const std::string &series);

} // namespace loco
