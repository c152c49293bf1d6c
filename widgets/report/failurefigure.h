// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Figs. 4.11–4.13: one column per CPG and training mode, one dot per failure
// scenario (mean fitness over the runs), coloured by the number of failed
// modules; the worst case of each column ringed.

#include "experiment/analysisfailures.h"

#include <QColor>

class QCustomPlot;

namespace loco {

// The colour of a scenario with `failed` stuck modules: green, yellow, red, then darker.
QColor failureColor(int failed);

// Draws the columns of `robot`.
void drawFailureFigure(QCustomPlot *plot, const AnalysisFailures &failures, const std::string &robot);

} // namespace loco
