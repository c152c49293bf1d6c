// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// One figure of the study report: drawn on an offscreen QCustomPlot, saved
// as PNG and SVG into DIR/figures/, the PNG kept for embedding in the HTML.

#include <QByteArray>
#include <QColor>
#include <QString>

#include <functional>

class QCustomPlot;

namespace loco {

struct ReportFigure
{
    QString name;    // file base name in figures/
    QString caption;
    QByteArray png;  // the PNG file's bytes
};

// Builds a plot with `draw`, writes figures/NAME.png and NAME.svg under
// `dir`; false (with `error` set) when a file cannot be written.
bool renderReportFigure(const QString &dir, ReportFigure &figure, const std::function<void(QCustomPlot *)> &draw,
                        QString *error, int width = 900, int height = 520);

// Report colours: a qualitative palette for methods and series.
QColor reportColor(int index);

// The legend in its own column right of the axis rect, where it hides no data.
void placeLegendRight(QCustomPlot *plot);

// A bold title row above the plot's axis rect.
void addReportTitle(QCustomPlot *plot, const QString &title);

} // namespace loco
