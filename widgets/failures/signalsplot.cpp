// SPDX-License-Identifier: GPL-3.0-or-later
#include "signalsplot.h"

#include "modulepalette.h"
#include "plot/axislabelwrapper.h"
#include "plot/plotexport.h"
#include "jobs/signalsjob.h"
#include "sim/spectrum.h"
#include "document/studiodocument.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QResizeEvent>
#include <QSplitter>
#include <QVBoxLayout>
#include "plot/modulegraphs.h"
#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace loco {

namespace {

void styleLegend(QCustomPlot *plot)
{
    QFont font = plot->font();
    font.setPointSizeF(font.pointSizeF() * 0.85);
    plot->legend->setFont(font);
    plot->legend->setBrush(QColor(255, 255, 255, 210));
    plot->legend->setVisible(true);
}

} // namespace

SignalsPlot::SignalsPlot(StudioDocument *document, QWidget *parent) : QWidget(parent), m_document(document)
{
    m_title = new QLabel(this);
    m_title->setWordWrap(true);
    m_timePlot = new QCustomPlot(this);
    m_spectrumPlot = new QCustomPlot(this);
    // The least that still shows every axis, tick label and legend entry
    // (the legend gets columns when short): a laptop's bottom dock.
    m_timePlot->setMinimumSize(220, 120);
    m_timePlot->installEventFilter(this);
    m_spectrumPlot->setMinimumSize(220, 120);
    new AxisLabelWrapper(m_timePlot); // at that height the y labels take two lines
    new AxisLabelWrapper(m_spectrumPlot);
    styleLegend(m_timePlot);
    // The legend sits right of the axes, so it never covers a signal.
    m_timePlot->axisRect()->insetLayout()->take(m_timePlot->legend);
    auto *side = new QCPLayoutGrid;
    m_timePlot->plotLayout()->addElement(0, 1, side);
    m_timePlot->plotLayout()->setColumnStretchFactor(1, 0.001);
    side->addElement(0, 0, m_timePlot->legend);
    side->addElement(1, 0, new QCPLayoutElement(m_timePlot)); // pushes the legend up
    side->setRowStretchFactor(0, 0.001);
    side->setMargins(QMargins(0, 0, 4, 0)); // the legend's right border stays inside the plot
    auto *margins = new QCPMarginGroup(m_timePlot);
    m_timePlot->axisRect()->setMarginGroup(QCP::msTop, margins);
    side->setMarginGroup(QCP::msTop, margins);
    styleLegend(m_spectrumPlot);

    // Two legend-only graphs say which line style is which, so the legend
    // needs one entry per module, not two.
    m_targetKey = m_timePlot->addGraph();
    m_targetKey->setPen(QPen(Qt::darkGray, 2));
    m_actualKey = m_timePlot->addGraph();
    m_actualKey->setPen(QPen(QColor(150, 150, 150), 1.5, Qt::DashLine));

    m_limitShade = new QCPItemRect(m_spectrumPlot);
    m_limitShade->setLayer(QStringLiteral("grid"));
    m_limitShade->setPen(Qt::NoPen);
    m_limitShade->setBrush(QColor(220, 40, 40, 28));
    m_limitLine = new QCPItemStraightLine(m_spectrumPlot);
    m_limitLine->setPen(QPen(QColor(200, 30, 30), 1.5, Qt::DashLine));
    m_limitLabel = new QCPItemText(m_spectrumPlot);
    // In the shaded region's top right corner, so it stays inside a narrow plot.
    m_limitLabel->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_limitLabel->position->setCoords(0.99, 0.02);
    m_limitLabel->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    m_limitLabel->setTextAlignment(Qt::AlignRight);
    m_limitLabel->setColor(QColor(170, 20, 20));
    m_limitLabel->setPadding(QMargins(4, 2, 4, 2));

    m_splitter = new QSplitter(Qt::Horizontal, this); // side by side until there is height for both
    m_splitter->addWidget(m_timePlot);
    m_splitter->addWidget(m_spectrumPlot);
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 1);

    auto *layout = new QVBoxLayout(this);
    auto *bar = new QHBoxLayout;
    bar->addWidget(m_title, 1);
    if (m_document) {
        m_secondsLabel = new QLabel(this);
        m_seconds = new QDoubleSpinBox(this);
        m_seconds->setRange(1, 120);
        m_seconds->setValue(20);
        m_seconds->setDecimals(0);
        m_secondsLabel->setBuddy(m_seconds);
        m_simulate = new QPushButton(this);
        connect(m_simulate, &QPushButton::clicked, this, [this] {
            if (isSimulating())
                cancelSimulation();
            else
                simulate(*m_document, m_seconds->value());
        });
        bar->addWidget(m_secondsLabel);
        bar->addWidget(m_seconds);
        bar->addWidget(m_simulate);
        // Another document: the old one's signals go.
        connect(m_document, &StudioDocument::documentReplaced, this, &SignalsPlot::clear);
    }
    m_export = new QPushButton(this);
    connect(m_export, &QPushButton::clicked, this, &SignalsPlot::exportPlots);
    bar->addWidget(m_export);
    layout->addLayout(bar);
    layout->addWidget(m_splitter, 1);
    retranslate();
    clear();
}

// The job's destructor cancels and joins.
SignalsPlot::~SignalsPlot() = default;

QCPGraph *SignalsPlot::targetGraph(int moduleId) const
{
    return graphForModule(m_targets, moduleId);
}

QCPGraph *SignalsPlot::actualGraph(int moduleId) const
{
    return graphForModule(m_actuals, moduleId);
}

QCPGraph *SignalsPlot::spectrumGraph(int moduleId) const
{
    return graphForModule(m_spectra, moduleId);
}

namespace {

// The state names of the failure panel, in its words.
QString healthText(ModuleHealth health)
{
    switch (health) {
    case ModuleHealth::Stuck: return QCoreApplication::translate("loco::FailurePanel", "stuck");
    case ModuleHealth::Limp: return QCoreApplication::translate("loco::FailurePanel", "limp");
    case ModuleHealth::Weak: return QCoreApplication::translate("loco::FailurePanel", "weak");
    case ModuleHealth::Healthy: break;
    }
    return QCoreApplication::translate("loco::FailurePanel", "healthy");
}

} // namespace

void SignalsPlot::clear()
{
    cancelSimulation(); // a result still coming is of what was shown before
    setTrajectory({}, SimConfig());
}

void SignalsPlot::setTrajectory(const Trajectory &trajectory, const SimConfig &config, const QString &title,
                                const FailureScenario &failures)
{
    for (QCPGraph *g : m_targets)
        m_timePlot->removeGraph(g);
    for (QCPGraph *g : m_actuals)
        m_timePlot->removeGraph(g);
    for (QCPGraph *g : m_spectra)
        m_spectrumPlot->removeGraph(g);
    m_targets.clear();
    m_actuals.clear();
    m_spectra.clear();
    m_subject = title;
    m_problem.clear();
    const std::vector<TrajectorySample> &samples = trajectory.samples;
    m_modules = samples.empty() ? 0 : static_cast<int>(samples.front().targets.size());
    const auto n = static_cast<qsizetype>(samples.size());

    QVector<double> time(n);
    for (qsizetype i = 0; i < n; ++i)
        time[i] = samples[static_cast<std::size_t>(i)].time;
    // The recorded rate (every step unless recordEvery said otherwise).
    const double rate = n > 1 && time.back() > time.front() ? double(n - 1) / (time.back() - time.front()) : 0;

    m_amplitude = 0;
    double peakAmplitude = 0, peakFrequency = 0;
    for (int id = 1; id <= m_modules; ++id) {
        const auto k = static_cast<std::size_t>(id - 1);
        QVector<double> target(n), actual(n);
        std::vector<double> centred(static_cast<std::size_t>(n));
        double sum = 0, low = 0, high = 0;
        for (qsizetype i = 0; i < n; ++i) {
            const TrajectorySample &s = samples[static_cast<std::size_t>(i)];
            target[i] = k < s.targets.size() ? s.targets[k] : 0.0;
            actual[i] = k < s.angles.size() ? s.angles[k] : 0.0;
            sum += target[i];
            low = i == 0 ? target[i] : std::min(low, target[i]);
            high = i == 0 ? target[i] : std::max(high, target[i]);
        }
        m_amplitude = std::max(m_amplitude, (high - low) / 2);

        const ModuleHealth health = failures.failure(id).health;
        const bool failed = health != ModuleHealth::Healthy;
        const QColor colour = failed ? QColor(110, 110, 115) : moduleLineColor(id);
        QCPGraph *t = m_timePlot->addGraph();
        t->setPen(QPen(colour, 2, failed ? Qt::DotLine : Qt::SolidLine));
        t->setName(failed ? tr("module %1 (%2)").arg(id).arg(healthText(health)) : tr("module %1").arg(id));
        t->setData(time, target, true);
        QCPGraph *a = m_timePlot->addGraph();
        a->setPen(QPen(failed ? colour : moduleColor(id), 2, Qt::DashLine));
        a->setName(tr("module %1 actual").arg(id));
        a->setData(time, actual, true);
        a->removeFromLegend();
        m_targets.push_back(t);
        m_actuals.push_back(a);

        // The mean is removed: a constant offset is no speed demand on the
        // hinge, and its leakage would hide the low bins.
        const double mean = n > 0 ? sum / double(n) : 0.0;
        for (qsizetype i = 0; i < n; ++i)
            centred[static_cast<std::size_t>(i)] = target[i] - mean;
        std::vector<double> frequencies;
        const std::vector<double> amplitude = amplitudeSpectrum(centred, rate, &frequencies);
        QCPGraph *sg = m_spectrumPlot->addGraph();
        sg->setPen(QPen(colour, 1.5));
        sg->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4)); // the FFT's bins
        sg->setName(tr("module %1").arg(id));
        sg->setData(QVector<double>(frequencies.begin(), frequencies.end()),
                    QVector<double>(amplitude.begin(), amplitude.end()), true);
        sg->removeFromLegend();
        m_spectra.push_back(sg);
        for (std::size_t b = 1; b < amplitude.size(); ++b)
            if (amplitude[b] > peakAmplitude) {
                peakAmplitude = amplitude[b];
                peakFrequency = frequencies[b];
            }
    }

    m_followable = m_amplitude > 1e-9 ? config.maxJointSpeed / (2 * std::numbers::pi * m_amplitude)
                                      : std::numeric_limits<double>::infinity();
    const bool limit = m_modules > 0 && std::isfinite(m_followable);
    m_limitLine->setVisible(limit);
    m_limitShade->setVisible(limit);
    m_limitLabel->setVisible(limit);
    m_spectrumPlot->legend->setVisible(false);

    // Time plot: the whole run, angles with a little room.
    m_targetKey->setVisible(m_modules > 0);
    m_actualKey->setVisible(m_modules > 0);
    m_timePlot->legend->setVisible(m_modules > 0);
    fitLegendColumns();
    if (n > 1)
        m_timePlot->xAxis->setRange(time.front(), time.back());
    else
        m_timePlot->xAxis->setRange(0, 10);
    if (m_modules > 0) {
        QCPRange range;
        bool ok = false;
        for (const auto &list : {m_targets, m_actuals})
            for (QCPGraph *g : list) {
                bool has = false;
                const QCPRange r = g->data()->valueRange(has);
                if (has)
                    range = ok ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
                ok = ok || has;
            }
        const double pad = std::max(0.08 * range.size(), 0.05);
        m_timePlot->yAxis->setRange(range.lower - pad, range.upper + pad);
    } else {
        m_timePlot->yAxis->setRange(-std::numbers::pi / 2, std::numbers::pi / 2);
    }

    // Spectrum: from 0 to past both the peak and the limit, at most Nyquist.
    double xmax = std::max({2.0, 4 * peakFrequency, limit ? 1.6 * m_followable : 0.0});
    if (rate > 0)
        xmax = std::min(xmax, rate / 2);
    m_spectrumPlot->xAxis->setRange(0, xmax);
    m_spectrumPlot->yAxis->setRange(0, peakAmplitude > 0 ? 1.15 * peakAmplitude : 1.0);
    if (limit) {
        m_limitLine->point1->setCoords(m_followable, 0);
        m_limitLine->point2->setCoords(m_followable, 1);
        m_limitShade->topLeft->setCoords(m_followable, 1e6);
        m_limitShade->bottomRight->setCoords(1e6, -1e6);
    }
    retranslate();
    m_timePlot->replot(QCustomPlot::rpQueuedReplot);
    m_spectrumPlot->replot(QCustomPlot::rpQueuedReplot);
}

bool SignalsPlot::simulate(const StudioDocument &document, double seconds)
{
    const std::optional<Organism> &organism = document.organism();
    if (!organism || organism->isEmpty())
        return false;
    // What the 3D view plays, with the physics it plays with.
    const auto scene = document.playedScene();
    const Gait gait = scene->gait.gait;
    QString name = scene->builtInWave ? tr("travelling wave") : scene->gait.name;
    if (!document.failures().isHealthy())
        name = tr("%1, failures %2").arg(name, QString::fromStdString(document.failures().toString()));
    m_job = std::make_unique<SignalsJob>(*organism, gait, document.failures(), seconds);
    connect(m_job.get(), &SignalsJob::finished, this, [this, name] {
        m_job->wait();
        setTrajectory(m_job->trajectory(), m_job->gait().config, name, m_job->failures());
        m_problem = m_job->problem();
        retranslate();
        Q_EMIT simulationFinished();
    });
    connect(m_job.get(), &SignalsJob::cancelled, this, [this] {
        m_job->wait();
        retranslate();
    });
    connect(m_job.get(), &SignalsJob::failed, this, [this](const QString &message) {
        m_job->wait();
        retranslate();
        Q_EMIT simulationFailed(message);
    });
    const bool started = m_job->start();
    retranslate();
    return started;
}

void SignalsPlot::cancelSimulation()
{
    if (m_job)
        m_job->cancel();
}

bool SignalsPlot::isSimulating() const
{
    return m_job && m_job->isRunning();
}

void SignalsPlot::exportPlots()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export signals"), QString(),
                                                      tr("PNG image (*.png);;PDF document (*.pdf);;SVG image (*.svg)"));
    if (path.isEmpty())
        return;
    // Two plots, two files: NAME.ext and NAME-spectrum.ext.
    const QFileInfo info(path);
    const QString suffix = info.suffix().isEmpty() ? QStringLiteral("png") : info.suffix();
    const QString base = info.path() + QLatin1Char('/') + info.completeBaseName();
    const QString spectrum = base + QStringLiteral("-spectrum.") + suffix;
    if (!exportPlot(m_timePlot, base + QLatin1Char('.') + suffix) || !exportPlot(m_spectrumPlot, spectrum))
        QMessageBox::warning(this, tr("Export signals"), tr("Could not write %1.").arg(path));
}

void SignalsPlot::retranslate()
{
    m_targetKey->setName(tr("target (solid)"));
    m_actualKey->setName(tr("actual (dashed)"));
    m_timePlot->xAxis->setLabel(tr("time (s)"));
    m_timePlot->yAxis->setLabel(tr("hinge angle (rad)"));
    m_spectrumPlot->xAxis->setLabel(tr("frequency (Hz)"));
    m_spectrumPlot->yAxis->setLabel(tr("target amplitude (rad)"));
    m_limitLabel->setText(tr("hinge limit %1 Hz\n(%2 rad/s at A = %3 rad)")
                              .arg(m_followable, 0, 'f', 2)
                              .arg(m_followable * 2 * std::numbers::pi * m_amplitude, 0, 'f', 1)
                              .arg(m_amplitude, 0, 'f', 2));
    const bool busy = isSimulating();
    if (busy)
        m_title->setText(tr("Simulating…"));
    else if (m_modules == 0)
        m_title->setText(tr("No signals yet."));
    else {
        const QString subject = m_subject.isEmpty() ? tr("Modules: %1").arg(m_modules) : m_subject;
        m_title->setText(m_problem.isEmpty() ? subject : tr("%1 — stopped early: %2").arg(subject, m_problem));
    }
    if (m_simulate) {
        m_secondsLabel->setText(tr("&Seconds:"));
        m_seconds->setSuffix(tr(" s"));
        m_simulate->setText(busy ? tr("Cancel") : tr("Simulate"));
        m_simulate->setToolTip(tr("Simulate the current gait (or the travelling wave) under the current failures."));
    }
    m_export->setText(tr("Export…"));
    m_export->setEnabled(m_modules > 0);
}

QSize SignalsPlot::minimumSizeHint() const
{
    // Side by side, whatever the orientation now: the plots go one above
    // the other only when there is height for both (resizeEvent), so a dock
    // may always be made as short as one plot.
    const QMargins margins = layout()->contentsMargins();
    const QSize bar = layout()->itemAt(0)->minimumSize();
    const int width = std::max(bar.width(), m_timePlot->minimumWidth() + m_splitter->handleWidth() +
                                                m_spectrumPlot->minimumWidth());
    const int height = bar.height() + layout()->spacing() +
                       std::max(m_timePlot->minimumHeight(), m_spectrumPlot->minimumHeight());
    return {width + margins.left() + margins.right(), height + margins.top() + margins.bottom()};
}

void SignalsPlot::resizeEvent(QResizeEvent *event)
{
    // The wide, short bottom dock shows the two plots side by side; a tall
    // one, one above the other if both fit.
    const int aboveEachOther = height() - m_splitter->height() + m_timePlot->minimumHeight() +
                               m_splitter->handleWidth() + m_spectrumPlot->minimumHeight();
    const Qt::Orientation wanted =
        width() > 2 * height() || height() < aboveEachOther ? Qt::Horizontal : Qt::Vertical;
    if (m_splitter->orientation() != wanted || !m_splitShared) {
        m_splitter->setOrientation(wanted);
        // Side by side the signals and their legend get two thirds, the
        // spectrum (and its hinge-limit label) the rest; until the user drags.
        const int room = wanted == Qt::Horizontal ? width() : height();
        m_splitter->setSizes(wanted == Qt::Horizontal ? QList<int>{2 * room / 3, room / 3} : QList<int>{room / 2, room / 2});
        m_splitShared = true;
    }
    QWidget::resizeEvent(event);
}

bool SignalsPlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_timePlot && event->type() == QEvent::Resize)
        fitLegendColumns();
    return QWidget::eventFilter(watched, event);
}

void SignalsPlot::fitLegendColumns()
{
    // As many rows as the plot's height holds, then another column: a
    // sixteen-module robot in a short dock still shows every entry.
    QCPLegend *legend = m_timePlot->legend;
    const int items = legend->itemCount();
    if (items == 0)
        return;
    const int rowHeight = std::max(legend->iconSize().height(), QFontMetrics(legend->font()).height())
                          + legend->rowSpacing() + 4; // an item's own top and bottom margin
    constexpr int kAxisAndFrame = 50;                 // the time axis below, the legend's border
    const int rows = std::clamp((m_timePlot->height() - kAxisAndFrame) / rowHeight, 1, items);
    if (legend->wrap() == rows)
        return;
    legend->setWrap(rows);
    legend->setFillOrder(QCPLayoutGrid::foRowsFirst, true);
    m_timePlot->replot(QCustomPlot::rpQueuedReplot);
}

void SignalsPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        m_timePlot->replot(QCustomPlot::rpQueuedReplot);
        m_spectrumPlot->replot(QCustomPlot::rpQueuedReplot);
    }
    QWidget::changeEvent(event);
}

} // namespace loco
