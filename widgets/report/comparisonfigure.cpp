// SPDX-License-Identifier: GPL-3.0-or-later
#include "comparisonfigure.h"

#include "reportfigure.h"

#include "plot/qcustomplotheader.h"

#include <algorithm>

namespace loco {

namespace {

int methodIndex(const ComparisonGroup &group, const std::string &method)
{
    const auto it = std::find(group.methods.begin(), group.methods.end(), method);
    return static_cast<int>(it - group.methods.begin());
}

} // namespace

void drawComparisonBoxes(QCustomPlot *plot, const ComparisonGroup &group)
{
    const int methods = std::max<int>(1, static_cast<int>(group.methods.size()));
    const double step = group.bins.empty() ? 1.0 : static_cast<double>(group.maxEvaluations) / group.bins.size();
    const double width = std::max(1e-9, step * 0.8 / methods);
    std::vector<bool> inLegend(group.methods.size(), false);
    for (const ComparisonBox &b : group.boxes) {
        if (b.box.n == 0)
            continue;
        const int m = methodIndex(group, b.method);
        const double key = static_cast<double>(b.evaluations) + (m - (methods - 1) / 2.0) * width;
        auto *box = new QCPStatisticalBox(plot->xAxis, plot->yAxis);
        const QColor color = reportColor(m);
        // Finished: pale, as the thesis's light blue boxes of final results.
        QColor fill = b.finished ? color.lighter(175) : color;
        fill.setAlpha(b.finished ? 255 : 150);
        box->setBrush(fill);
        QPen pen(b.finished ? color.lighter(140) : color.darker(120));
        box->setPen(pen);
        box->setWhiskerPen(QPen(pen.color(), 1, Qt::SolidLine));
        box->setMedianPen(QPen(Qt::black, 2));
        box->setWidth(width * 0.9);
        box->setWhiskerWidth(width * 0.5);
        box->setOutlierStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, pen.color(), 4));
        box->addData(key, b.box.lowerWhisker, b.box.lowerQuartile, b.box.median, b.box.upperQuartile,
                     b.box.upperWhisker, QVector<double>(b.box.outliers.begin(), b.box.outliers.end()));
        const auto slot = static_cast<std::size_t>(m);
        if (slot < inLegend.size() && !inLegend[slot] && !b.finished) {
            box->setName(QString::fromStdString(b.method));
            inLegend[slot] = true;
        } else {
            box->removeFromLegend();
        }
    }
    placeLegendRight(plot);
    plot->xAxis->setLabel(QStringLiteral("true fitness evaluations"));
    plot->yAxis->setLabel(QStringLiteral("best fitness so far"));
    plot->rescaleAxes();
    plot->xAxis->setRange(0, static_cast<double>(group.maxEvaluations) + step * 0.6);
    const QCPRange range = plot->yAxis->range();
    const double pad = std::max(1e-9, 0.05 * range.size());
    plot->yAxis->setRange(range.lower - pad, range.upper + pad);
    addReportTitle(plot, QString::fromStdString(group.name) + QStringLiteral(": best fitness by true evaluations"));
}

void drawComparisonMedians(QCustomPlot *plot, const ComparisonGroup &group)
{
    for (std::size_t m = 0; m < group.methods.size(); ++m) {
        QVector<double> x, y;
        for (const ComparisonPoint &p : group.curve) {
            if (p.method == group.methods[m]) {
                x.push_back(static_cast<double>(p.evaluations));
                y.push_back(p.median);
            }
        }
        QCPGraph *graph = plot->addGraph();
        graph->setName(QString::fromStdString(group.methods[m]));
        graph->setPen(QPen(reportColor(static_cast<int>(m)), 2));
        // Best so far holds until the next history row: steps, not slopes.
        graph->setLineStyle(QCPGraph::lsStepLeft);
        graph->setData(x, y, true);
    }
    placeLegendRight(plot);
    plot->xAxis->setLabel(QStringLiteral("true fitness evaluations"));
    plot->yAxis->setLabel(QStringLiteral("median best fitness so far"));
    plot->rescaleAxes();
    plot->xAxis->setRange(0, std::max<double>(1, static_cast<double>(group.maxEvaluations)));
    const QCPRange range = plot->yAxis->range();
    const double pad = std::max(1e-9, 0.05 * range.size());
    plot->yAxis->setRange(range.lower - pad, range.upper + pad);
    addReportTitle(plot, QString::fromStdString(group.name) + QStringLiteral(": median curves"));
}

} // namespace loco
