// SPDX-License-Identifier: GPL-3.0-or-later
#include "refineplot.h"

#include "plot/qcustomplotheader.h"

#include <QVBoxLayout>

#include <algorithm>

namespace loco {

RefinePlot::RefinePlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(360, 220);
    m_trials = m_plot->addGraph();
    m_trials->setLineStyle(QCPGraph::lsNone);
    m_trials->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x1f, 0x77, 0xb4), 6));
    m_bestLine = m_plot->addGraph();
    m_bestLine->setLineStyle(QCPGraph::lsStepLeft);
    m_bestLine->setPen(QPen(QColor(0xd6, 0x27, 0x28), 2));
    m_startLine = m_plot->addGraph();
    m_startLine->setPen(QPen(Qt::gray, 1, Qt::DashLine));
    m_plot->legend->setVisible(true);
    m_plot->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    retranslate();
    clear();
}

RefinePlot::~RefinePlot() = default;

void RefinePlot::retranslate()
{
    m_trials->setName(tr("Trial fitness"));
    m_bestLine->setName(tr("Best so far"));
    m_startLine->setName(tr("Start gait"));
    m_plot->xAxis->setLabel(tr("Trial"));
    m_plot->yAxis->setLabel(tr("Fitness on the robot"));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void RefinePlot::clear()
{
    m_trials->data()->clear();
    m_bestLine->data()->clear();
    m_startLine->data()->clear();
    m_count = 0;
    m_best = m_start = 0;
    m_plot->xAxis->setRange(0.5, 10.5);
    m_plot->yAxis->setRange(0, 1);
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void RefinePlot::addTrial(int index, double fitness)
{
    const double x = index + 1; // people count trials from 1
    m_trials->addData(x, fitness);
    if (m_count == 0 || fitness > m_best)
        m_best = fitness;
    if (index == 0)
        m_start = fitness;
    m_bestLine->addData(x, m_best);
    ++m_count;
    m_startLine->data()->clear();
    m_startLine->addData(0.5, m_start);
    m_startLine->addData(std::max(10.5, x + 0.5), m_start);
    m_plot->xAxis->setRange(0.5, std::max(10.5, x + 0.5));
    bool found = false;
    const QCPRange y = m_trials->data()->valueRange(found);
    if (found) {
        const double pad = std::max(0.05, 0.1 * (y.upper - y.lower));
        m_plot->yAxis->setRange(y.lower - pad, y.upper + pad);
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace loco
