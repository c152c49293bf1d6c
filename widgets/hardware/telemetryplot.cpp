// SPDX-License-Identifier: GPL-3.0-or-later
#include "telemetryplot.h"

#include "modulepalette.h"
#include "plot/axislabelwrapper.h"
#include "plot/plotexport.h"

#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QToolButton>
#include <QVBoxLayout>
#include "plot/modulegraphs.h"
#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

constexpr int kReplotIntervalMs = 100;  // at most ten redraws a second, however fast telemetry comes
constexpr double kKeepWindows = 6;      // robot data older than this many windows is dropped

bool isMoving(std::uint8_t state)
{
    return state == std::uint8_t(RobotState::Running) || state == std::uint8_t(RobotState::Streaming);
}

} // namespace

TelemetryPlot::TelemetryPlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    m_title = new QLabel(this);
    m_title->setWordWrap(true);
    m_selector = new QComboBox(this);
    m_selector->setObjectName(QStringLiteral("telemetryModuleSelector"));
    m_selector->setSizeAdjustPolicy(QComboBox::AdjustToContents); // "Všechny moduly" is longer than "All modules"
    connect(m_selector, &QComboBox::currentIndexChanged, this, [this](int index) {
        m_visible = std::max(0, index);
        applyVisibility();
    });
    m_export = new QToolButton(this);
    connect(m_export, &QToolButton::clicked, this, &TelemetryPlot::exportDialog);
    m_clear = new QToolButton(this);
    connect(m_clear, &QToolButton::clicked, this, &TelemetryPlot::clearRobot);
    auto *bar = new QHBoxLayout;
    bar->addWidget(m_title, 1);
    bar->addWidget(m_selector);
    bar->addWidget(m_export);
    bar->addWidget(m_clear);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(m_plot, 1);

    m_plot->setMinimumSize(280, 240); // the axes stay readable above a legend of three rows
    m_plot->installEventFilter(this); // a new width: as many legend columns as fit
    new AxisLabelWrapper(m_plot);      // a short plot: the y label in lines
    m_plot->setNoAntialiasingOnDrag(true);
    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    m_plot->legend->setFont(legendFont);
    m_plot->legend->setBrush(Qt::NoBrush);
    m_plot->legend->setBorderPen(Qt::NoPen);
    m_plot->legend->setVisible(true);
    // In rows under the axes: the legend never covers the curves.
    m_plot->axisRect()->insetLayout()->take(m_plot->legend);
    m_plot->plotLayout()->addElement(1, 0, m_plot->legend);
    m_plot->plotLayout()->setRowStretchFactor(1, 0.001);
    m_plot->legend->setFillOrder(QCPLegend::foColumnsFirst);
    m_plot->xAxis->setRange(0, m_window);
    m_plot->yAxis->setRange(-1, 1);

    // Legend-only graphs say which line style is which, so each module
    // needs one legend entry, not three.
    m_commandedKey = m_plot->addGraph();
    m_commandedKey->setPen(QPen(Qt::darkGray, 1));
    m_actualKey = m_plot->addGraph();
    m_actualKey->setPen(QPen(Qt::darkGray, 2.2));
    m_simulatedKey = m_plot->addGraph();
    m_simulatedKey->setPen(QPen(QColor(150, 150, 150), 1.5, Qt::DashLine));

    m_replotTimer.setSingleShot(true);
    m_replotTimer.setInterval(kReplotIntervalMs);
    connect(&m_replotTimer, &QTimer::timeout, this, &TelemetryPlot::replotNow);
    retranslate();
}

TelemetryPlot::~TelemetryPlot() = default;

void TelemetryPlot::retranslate()
{
    m_plot->xAxis->setLabel(tr("Gait time (s)"));
    m_plot->yAxis->setLabel(tr("Hinge angle (rad)"));
    m_commandedKey->setName(tr("robot: commanded"));
    m_actualKey->setName(tr("robot: actual"));
    m_simulatedKey->setName(tr("simulation: actual"));
    for (int id = 1; id <= moduleCount(); ++id)
        actualGraph(id)->setName(tr("Module %1").arg(id));
    m_selector->setToolTip(tr("Show every module or only one"));
    m_export->setText(tr("Export…"));
    m_export->setToolTip(tr("Save the plot as PNG, SVG or PDF"));
    m_clear->setText(tr("Clear"));
    m_clear->setToolTip(tr("Forget the robot's samples (the simulation stays)"));
    m_title->setText(m_simTitle.isEmpty() ? tr("Telemetry") : tr("Telemetry against the simulation of %1").arg(m_simTitle));
    rebuildSelector();
    fitLegendColumns();
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool TelemetryPlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot && event->type() == QEvent::Resize)
        fitLegendColumns();
    return QWidget::eventFilter(watched, event);
}

void TelemetryPlot::fitLegendColumns()
{
    // As many columns as the plot is wide, then another row: the legend
    // under the axes is never wider than the plot (five Czech entries in a
    // row are wider than a laptop's dock).
    QCPLegend *legend = m_plot->legend;
    const int items = legend->itemCount();
    if (items == 0)
        return;
    const int before = legend->wrap();
    int columns = items;
    for (; columns > 1; --columns) {
        legend->setWrap(columns);
        legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
        if (legend->minimumOuterSizeHint().width() <= m_plot->width())
            break;
    }
    legend->setWrap(columns);
    legend->setFillOrder(QCPLayoutGrid::foColumnsFirst, true);
    if (columns != before)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TelemetryPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void TelemetryPlot::rebuildSelector()
{
    const QSignalBlocker block(m_selector);
    m_selector->clear();
    m_selector->addItem(tr("All modules"));
    for (int id = 1; id <= moduleCount(); ++id)
        m_selector->addItem(tr("Module %1").arg(id));
    m_selector->setCurrentIndex(std::min(m_visible, moduleCount()));
}

void TelemetryPlot::setModuleCount(int modules)
{
    for (auto *list : {&m_commanded, &m_actual, &m_simulated}) {
        for (QCPGraph *g : *list)
            m_plot->removeGraph(g);
        list->clear();
    }
    for (int id = 1; id <= modules; ++id) {
        const QColor strong = moduleLineColor(id);
        QCPGraph *commanded = m_plot->addGraph();
        commanded->setPen(QPen(strong, 1));
        commanded->removeFromLegend();
        QCPGraph *actual = m_plot->addGraph();
        actual->setPen(QPen(strong, 2.2));
        QCPGraph *simulated = m_plot->addGraph();
        simulated->setPen(QPen(moduleColor(id).darker(115), 1.5, Qt::DashLine));
        simulated->removeFromLegend();
        m_commanded.push_back(commanded);
        m_actual.push_back(actual);
        m_simulated.push_back(simulated);
    }
    m_visible = 0;
    m_lastTime = -1;
    m_samples = 0;
    m_simSamples = 0;
    m_simTitle.clear();
    retranslate();
    applyVisibility();
}

void TelemetryPlot::addTelemetry(const Telemetry &telemetry)
{
    if (!isMoving(telemetry.state))
        return;
    const double t = telemetry.gaitTime;
    if (t < m_lastTime)
        clearRobot(); // the gait started again
    m_lastTime = t;
    for (const ModuleTelemetry &m : telemetry.modules) {
        QCPGraph *commanded = commandedGraph(m.moduleId);
        if (!commanded)
            continue;
        commanded->addData(t, m.commanded);
        actualGraph(m.moduleId)->addData(t, m.actual);
    }
    ++m_samples;
    scheduleReplot();
}

void TelemetryPlot::setSimulation(const Trajectory &trajectory, const QString &title)
{
    for (QCPGraph *g : m_simulated)
        g->data()->clear();
    for (const TrajectorySample &s : trajectory.samples)
        for (std::size_t i = 0; i < m_simulated.size() && i < s.angles.size(); ++i)
            m_simulated[i]->addData(s.time, s.angles[i]);
    m_simSamples = static_cast<int>(trajectory.samples.size());
    m_simTitle = title;
    retranslate();
    scheduleReplot();
}

void TelemetryPlot::markTrial(const QString &text, double endGaitTime)
{
    if (!m_trialLine) {
        m_trialLine = new QCPItemStraightLine(m_plot);
        m_trialLine->setPen(QPen(palette().color(QPalette::WindowText), 1, Qt::DashDotLine));
        m_trialText = new QCPItemText(m_plot);
        m_trialText->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
        m_trialText->setTextAlignment(Qt::AlignRight);
        m_trialText->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        m_trialText->setPadding(QMargins(4, 2, 4, 2));
        // On a plot full of hinge curves the read-out needs its own ground.
        m_trialText->setBrush(palette().color(QPalette::Base));
        m_trialText->setPen(QPen(palette().color(QPalette::Mid)));
    }
    m_trialLine->point1->setCoords(endGaitTime, 0);
    m_trialLine->point2->setCoords(endGaitTime, 1);
    m_trialText->position->setCoords(endGaitTime, 0.02);
    m_trialText->setText(text);
    m_trialLine->setVisible(true);
    m_trialText->setVisible(true);
    scheduleReplot();
}

QString TelemetryPlot::trialMark() const
{
    return m_trialText && m_trialText->visible() ? m_trialText->text() : QString();
}

void TelemetryPlot::markSwitch(const QString &text, double gaitTime)
{
    // Switches in the robot's own colour (the failure panel's robot red).
    const QColor colour(183, 28, 28);
    auto *line = new QCPItemStraightLine(m_plot);
    line->setPen(QPen(colour, 1.5, Qt::DashLine));
    line->point1->setCoords(gaitTime, 0);
    line->point2->setCoords(gaitTime, 1);
    auto *label = new QCPItemText(m_plot);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
    label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
    // Below the trial read-out, and one step lower per switch so that two
    // switches close together stay readable.
    label->position->setCoords(gaitTime, 0.12 + 0.08 * static_cast<double>(m_switches.size() % 4));
    label->setPadding(QMargins(3, 1, 3, 1));
    label->setColor(colour);
    label->setBrush(palette().color(QPalette::Base));
    label->setText(text);
    m_switches.emplace_back(line, label);
    scheduleReplot();
}

QStringList TelemetryPlot::switchMarks() const
{
    QStringList marks;
    for (const auto &[line, label] : m_switches)
        marks << label->text();
    return marks;
}

void TelemetryPlot::clearRobot()
{
    if (m_trialLine) {
        m_trialLine->setVisible(false);
        m_trialText->setVisible(false);
    }
    for (const auto &[line, label] : m_switches) {
        m_plot->removeItem(line);
        m_plot->removeItem(label);
    }
    m_switches.clear();
    for (auto *list : {&m_commanded, &m_actual})
        for (QCPGraph *g : *list)
            g->data()->clear();
    m_lastTime = -1;
    m_samples = 0;
    scheduleReplot();
}

void TelemetryPlot::clearSimulation()
{
    for (QCPGraph *g : m_simulated)
        g->data()->clear();
    m_simSamples = 0;
    m_simTitle.clear();
    retranslate();
    scheduleReplot();
}

QString TelemetryPlot::title() const
{
    return m_title->text();
}

void TelemetryPlot::setVisibleModule(int id)
{
    m_selector->setCurrentIndex(std::clamp(id, 0, moduleCount()));
}

void TelemetryPlot::setWindowSeconds(double seconds)
{
    m_window = std::max(1.0, seconds);
    scheduleReplot();
}

void TelemetryPlot::applyVisibility()
{
    // The legend lists what is drawn, in module order.
    for (QCPGraph *g : m_actual)
        g->removeFromLegend();
    for (int id = 1; id <= moduleCount(); ++id) {
        const bool shown = m_visible == 0 || m_visible == id;
        for (QCPGraph *g : {commandedGraph(id), actualGraph(id), simulatedGraph(id)})
            g->setVisible(shown);
        if (shown)
            actualGraph(id)->addToLegend();
    }
    fitLegendColumns();
    scheduleReplot();
}

QCPGraph *TelemetryPlot::commandedGraph(int moduleId) const
{
    return graphForModule(m_commanded, moduleId);
}

QCPGraph *TelemetryPlot::actualGraph(int moduleId) const
{
    return graphForModule(m_actual, moduleId);
}

QCPGraph *TelemetryPlot::simulatedGraph(int moduleId) const
{
    return graphForModule(m_simulated, moduleId);
}

void TelemetryPlot::scheduleReplot()
{
    if (!m_replotTimer.isActive())
        m_replotTimer.start();
}

void TelemetryPlot::replotNow()
{
    m_replotTimer.stop();
    // The window ends at the newest sample; the simulation alone shows from 0.
    const double end = std::max(m_window, m_lastTime);
    const double begin = end - m_window;
    m_plot->xAxis->setRange(begin, end);
    const double drop = begin - (kKeepWindows - 1) * m_window;
    if (drop > 0)
        for (auto *list : {&m_commanded, &m_actual})
            for (QCPGraph *g : *list)
                g->data()->removeBefore(drop);

    bool found = false;
    QCPRange range;
    for (auto *list : {&m_commanded, &m_actual, &m_simulated})
        for (QCPGraph *g : *list) {
            if (!g->visible())
                continue;
            bool ok = false;
            const QCPRange r = g->getValueRange(ok, QCP::sdBoth, m_plot->xAxis->range());
            if (!ok)
                continue;
            range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
            found = true;
        }
    if (found) {
        // At least ±0.1 rad, so a module held still is not magnified into noise.
        const double mid = (range.lower + range.upper) / 2;
        const double half = std::max(0.1, range.size() / 2 * 1.1);
        m_plot->yAxis->setRange(mid - half, mid + half);
    }
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

bool TelemetryPlot::exportTo(const QString &path, int width, int height)
{
    replotNow();
    return exportPlot(m_plot, path, width, height);
}

void TelemetryPlot::exportDialog()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export telemetry plot"), QString(),
                                                      tr("PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf)"));
    if (!path.isEmpty() && !exportTo(path))
        QMessageBox::warning(this, tr("Export telemetry plot"), tr("Could not write %1.").arg(path));
}

} // namespace loco
