#include "failurematrixplot.h"

#include <algorithm>
#include <cmath>

namespace loco {

FailureMatrixPlot::FailureMatrixPlot(QWidget *parent) : QCustomPlot(parent)
{
    // The healthy dot is drawn last so a cloud of failures cannot hide it.
    addLayer(QStringLiteral("healthy"), layer(QStringLiteral("main")), QCustomPlot::limAbove);
    for (int failed = 0; failed <= kMaxFailedShown; ++failed) {
        QCPGraph *graph = addGraph();
        graph->setLineStyle(QCPGraph::lsNone);
        const QColor colour = colorForFailed(failed);
        graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour.darker(130), colour, 8));
        if (failed == 0)
            graph->setLayer(QStringLiteral("healthy"));
        m_graphs.push_back(graph);
    }
    // One row under the axes: the legend never hides a dot.
    axisRect()->insetLayout()->take(legend);
    plotLayout()->addElement(1, 0, legend);
    plotLayout()->setRowStretchFactor(1, 0.001);
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    legend->setBorderPen(Qt::NoPen);
    legend->setVisible(true);
    xAxis->grid()->setVisible(false);
    xAxis->setTicker(QSharedPointer<QCPAxisTickerText>::create());
    setMinimumSize(240, 180);
    retranslate();
    clearMatrix();
}

QColor FailureMatrixPlot::colorForFailed(int failed)
{
    switch (std::clamp(failed, 0, kMaxFailedShown)) {
    case 0: return QColor(0x2e, 0xa0, 0x43);  // green
    case 1: return QColor(0xf0, 0xa0, 0x10);  // yellow-orange
    case 2: return QColor(0xd6, 0x27, 0x28);  // red
    default: return QColor(0x7a, 0x0a, 0x0a); // dark red
    }
}

QCPGraph *FailureMatrixPlot::graphForFailed(int failed) const
{
    return m_graphs[static_cast<std::size_t>(std::clamp(failed, 0, kMaxFailedShown))];
}

void FailureMatrixPlot::clearMatrix()
{
    setMatrix(FailureMatrix());
}

void FailureMatrixPlot::setMatrix(const FailureMatrix &matrix)
{
    m_matrix = matrix;
    std::vector<QVector<double>> keys(m_graphs.size()), values(m_graphs.size());
    double low = 0, high = 0;
    bool any = false;
    for (std::size_t g = 0; g < matrix.fitness.size(); ++g)
        for (std::size_t s = 0; s < matrix.fitness[g].size() && s < matrix.scenarios.size(); ++s) {
            const double f = matrix.fitness[g][s];
            const auto slot = static_cast<std::size_t>(
                std::clamp(FailureMatrix::failedCount(matrix.scenarios[s]), 0, kMaxFailedShown));
            keys[slot].push_back(double(g));
            values[slot].push_back(f);
            low = any ? std::min(low, f) : f;
            high = any ? std::max(high, f) : f;
            any = true;
        }
    for (std::size_t i = 0; i < m_graphs.size(); ++i) {
        m_graphs[i]->setData(keys[i], values[i], true);
        // Only the failure counts that occur are listed in the legend.
        if (keys[i].isEmpty())
            m_graphs[i]->removeFromLegend();
        else
            m_graphs[i]->addToLegend();
    }
    // Columns at 0..n-1 with the gait names as tick labels.
    auto ticker = qSharedPointerCast<QCPAxisTickerText>(xAxis->ticker());
    ticker->clear();
    for (std::size_t g = 0; g < matrix.gaitNames.size(); ++g)
        ticker->addTick(double(g), matrix.gaitNames[g]);
    const int columns = std::max<int>(1, static_cast<int>(matrix.gaitNames.size()));
    xAxis->setRange(-0.5, columns - 0.5);
    if (any) {
        const double margin = std::max(0.05 * (high - low), 0.02);
        yAxis->setRange(std::min(low, 0.0) - margin, high + margin);
    } else {
        yAxis->setRange(0, 1);
    }
    legend->setVisible(any);
    replot(QCustomPlot::rpQueuedReplot);
}

void FailureMatrixPlot::retranslate()
{
    m_graphs[0]->setName(tr("healthy"));
    // Spelled out: English has no plural forms file to fill in "%n".
    m_graphs[1]->setName(tr("1 failed module"));
    m_graphs[2]->setName(tr("2 failed modules"));
    m_graphs[3]->setName(tr("3 or more failed modules"));
    xAxis->setLabel(tr("gait"));
    yAxis->setLabel(tr("fitness (Eq. 4.1)"));
    replot(QCustomPlot::rpQueuedReplot);
}

void FailureMatrixPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QCustomPlot::changeEvent(event);
}

} // namespace loco
