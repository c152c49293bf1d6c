// SPDX-License-Identifier: GPL-3.0-or-later
#include "sweepfigure.h"

#include "reportfigure.h"

#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace loco {

namespace {

struct Line
{
    QVector<double> x, mean, sd, p, time;
};

} // namespace

void drawSweepFigure(QCustomPlot *plot, const AnalysisSweep &sweep, const std::string &series)
{
    // x: the first key's numbers; text positions when a value is not a number.
    std::vector<const SweepRow *> rows;
    for (const SweepRow &r : sweep.rows) {
        if (r.series == series)
            rows.push_back(&r);
    }
    if (rows.empty())
        return;
    const bool numeric = std::all_of(rows.begin(), rows.end(), [](const SweepRow *r) {
        return !r->coordinates.empty() && r->coordinates.front().second.number.has_value();
    });
    QSharedPointer<QCPAxisTickerText> textTicker;
    std::map<std::string, double> textPositions;
    if (!numeric)
        textTicker.reset(new QCPAxisTickerText);

    std::map<std::string, Line> lines; // one per value of the other baseline keys
    std::vector<std::string> lineOrder;
    for (const SweepRow *r : rows) {
        std::string rest;
        for (std::size_t i = 1; i < r->coordinates.size(); ++i)
            rest += (rest.empty() ? "" : " ") + r->coordinates[i].first + "=" + r->coordinates[i].second.text;
        if (!lines.count(rest))
            lineOrder.push_back(rest);
        Line &line = lines[rest];
        double x = 0;
        const std::string label = r->coordinates.empty() ? std::string() : r->coordinates.front().second.text;
        if (numeric) {
            x = *r->coordinates.front().second.number;
        } else {
            auto [it, inserted] = textPositions.emplace(label, static_cast<double>(textPositions.size() + 1));
            if (inserted)
                textTicker->addTick(it->second, QString::fromStdString(label));
            x = it->second;
        }
        line.x.push_back(x);
        line.mean.push_back(r->meanBest);
        line.sd.push_back(std::isnan(r->sdBest) ? 0 : r->sdBest);
        line.p.push_back(r->pValue);
        line.time.push_back(r->relativeTime);
    }

    placeLegendRight(plot);
    plot->yAxis2->setVisible(true);
    plot->yAxis2->setLabel(QStringLiteral("p-value, relative time"));
    plot->xAxis->setLabel(QString::fromStdString(sweep.keys.empty() ? std::string() : sweep.keys.front()));
    plot->yAxis->setLabel(QStringLiteral("mean best fitness"));
    if (textTicker)
        plot->xAxis->setTicker(textTicker);
    double rightMax = 1.0;
    int index = 0;
    for (const std::string &name : lineOrder) {
        const Line &line = lines[name];
        const QString suffix = name.empty() ? QString() : QStringLiteral(" (") + QString::fromStdString(name) + QLatin1Char(')');
        const QColor color = reportColor(index++);
        QCPGraph *mean = plot->addGraph(plot->xAxis, plot->yAxis);
        mean->setName(QStringLiteral("mean best fitness") + suffix);
        mean->setPen(QPen(color, 2));
        mean->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 7));
        mean->setData(line.x, line.mean);
        auto *errors = new QCPErrorBars(plot->xAxis, plot->yAxis);
        errors->removeFromLegend();
        errors->setDataPlottable(mean);
        errors->setData(line.sd);
        errors->setPen(QPen(color, 1));
        const bool tested = std::any_of(line.p.begin(), line.p.end(), [](double v) { return !std::isnan(v); });
        if (!tested)
            continue;
        QCPGraph *p = plot->addGraph(plot->xAxis, plot->yAxis2);
        p->setName(QStringLiteral("Welch p-value vs baseline") + suffix);
        p->setPen(QPen(color, 1.5, Qt::DashLine));
        p->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangle, 7));
        p->setData(line.x, line.p);
        QCPGraph *time = plot->addGraph(plot->xAxis, plot->yAxis2);
        time->setName(QStringLiteral("relative time") + suffix);
        time->setPen(QPen(color, 1.5, Qt::DotLine));
        time->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, 6));
        time->setData(line.x, line.time);
        for (double t : line.time) {
            if (std::isfinite(t))
                rightMax = std::max(rightMax, t);
        }
    }
    plot->rescaleAxes();
    const QCPRange range = plot->yAxis->range();
    const double pad = std::max(1e-9, 0.1 * range.size());
    plot->yAxis->setRange(range.lower - pad, range.upper + pad);
    plot->yAxis2->setRange(0, rightMax * 1.08);
    const QCPRange x = plot->xAxis->range();
    const double xpad = std::max(0.5 * (numeric ? 0.05 : 1.0), 0.06 * x.size());
    plot->xAxis->setRange(x.lower - xpad, x.upper + xpad);
    if (!sweep.keys.empty() && sweep.pMin > 0) {
        // The Table 4.1 rule's threshold, for reading the choice off the plot.
        auto *threshold = new QCPItemStraightLine(plot);
        threshold->point1->setAxes(plot->xAxis, plot->yAxis2);
        threshold->point2->setAxes(plot->xAxis, plot->yAxis2);
        threshold->point1->setCoords(0, sweep.pMin);
        threshold->point2->setCoords(1, sweep.pMin);
        threshold->setPen(QPen(QColor(150, 150, 150), 1, Qt::DashDotLine));
    }
    addReportTitle(plot, QString::fromStdString(series));
}

} // namespace loco
