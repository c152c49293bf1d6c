// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurefigure.h"

#include "reportfigure.h"

#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <map>

namespace loco {

QColor failureColor(int failed)
{
    // The thesis's colours: healthy green, one failure yellow, two red.
    switch (failed) {
    case 0: return QColor(40, 170, 60);
    case 1: return QColor(235, 190, 0);
    case 2: return QColor(215, 40, 30);
    default: return QColor(120, 20, 90);
    }
}

void drawFailureFigure(QCustomPlot *plot, const AnalysisFailures &failures, const std::string &robot)
{
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    std::map<int, std::pair<QVector<double>, QVector<double>>> dots; // failed count -> (x, y)
    QVector<double> worstX, worstY;
    double column = 0;
    for (const FailureColumn &c : failures.columns) {
        if (c.robot != robot)
            continue;
        column += 1;
        ticker->addTick(column, QString::fromStdString(c.cpg) + QLatin1Char('\n') + QString::fromStdString(c.training)
                                    + (c.context.empty() ? QString() : QLatin1Char('\n') + QString::fromStdString(c.context)));
        for (const FailurePoint &p : c.points) {
            dots[p.failedCount].first.push_back(column);
            dots[p.failedCount].second.push_back(p.mean);
        }
        if (c.worst >= 0 && c.points[static_cast<std::size_t>(c.worst)].failedCount > 0) {
            worstX.push_back(column);
            worstY.push_back(c.points[static_cast<std::size_t>(c.worst)].mean);
        }
    }
    // Higher failure counts first so the healthy dot stays on top.
    for (auto it = dots.rbegin(); it != dots.rend(); ++it) {
        QCPGraph *graph = plot->addGraph();
        graph->setLineStyle(QCPGraph::lsNone);
        const QColor color = failureColor(it->first);
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, color, 9)); // filled with the pen colour
        graph->setName(it->first == 0 ? QStringLiteral("healthy")
                                      : QStringLiteral("%1 failed module%2").arg(it->first).arg(it->first == 1 ? QLatin1String("") : QLatin1String("s")));
        graph->setData(it->second.first, it->second.second, false);
    }
    if (!worstX.isEmpty()) {
        QCPGraph *worst = plot->addGraph();
        worst->setLineStyle(QCPGraph::lsNone);
        worst->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QPen(Qt::black, 1.5), Qt::NoBrush, 16));
        worst->setName(QStringLiteral("worst case of the column"));
        worst->setData(worstX, worstY, false);
    }
    plot->xAxis->setTicker(ticker);
    plot->xAxis->setSubTicks(false);
    plot->xAxis->setLabel(QStringLiteral("CPG / training mode"));
    plot->yAxis->setLabel(QStringLiteral("mean fitness over runs"));
    placeLegendRight(plot);
    plot->rescaleAxes();
    plot->xAxis->setRange(0.4, column + 0.6);
    const QCPRange range = plot->yAxis->range();
    const double pad = std::max(0.02, 0.08 * range.size());
    plot->yAxis->setRange(std::min(0.0, range.lower - pad), range.upper + pad);
    addReportTitle(plot, QString::fromStdString(robot) + QStringLiteral(" under failures (up to %1 failed)")
                             .arg(failures.maxFailed));
}

} // namespace loco
