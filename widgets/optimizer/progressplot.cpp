// SPDX-License-Identifier: GPL-3.0-or-later
#include "progressplot.h"

#include "document/studiodocument.h"

#include "fitnessaxes.h"
#include "historyfile.h"
#include "experiment/bestsofarspread.h"
#include "plot/plotexport.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QJsonObject>
#include <QToolButton>
#include <QToolTip>
#include <QVBoxLayout>
#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <array>

namespace loco {

namespace {

// Distinguishable on white and in print (Tableau 10).
constexpr std::array<QRgb, 8> kPalette{0x1f77b4, 0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf};

constexpr int kReplotIntervalMs = 100; // at most ten redraws a second, however fast records come

// Fits `axis` to its graphs with a small margin; `fromZero` keeps 0 in view.
void fit(QCPAxis *axis, bool fromZero, double margin)
{
    bool found = false;
    QCPRange range;
    for (QCPAbstractPlottable *p : axis->plottables()) {
        bool ok = false;
        const QCPRange r = p->keyAxis() == axis ? p->getKeyRange(ok) : p->getValueRange(ok);
        if (!ok)
            continue;
        range = found ? QCPRange(std::min(range.lower, r.lower), std::max(range.upper, r.upper)) : r;
        found = true;
    }
    if (!found) {
        axis->setRange(0, 1); // nothing plotted: no ranges left over from earlier runs
        return;
    }
    if (fromZero)
        range.lower = std::min(range.lower, 0.0);
    double size = range.size();
    if (size <= 0)
        size = std::max(1e-3, std::abs(range.upper) * 0.1);
    axis->setRange(fromZero && range.lower >= 0 ? range.lower : range.lower - margin * size, range.upper + margin * size);
}

} // namespace

ProgressPlot::ProgressPlot(QWidget *parent) : QWidget(parent), m_plot(new QCustomPlot(this))
{
    m_openButton = new QToolButton(this);
    m_exportButton = new QToolButton(this);
    m_clearButton = new QToolButton(this);
    connect(m_openButton, &QToolButton::clicked, this, &ProgressPlot::openHistoryDialog);
    connect(m_exportButton, &QToolButton::clicked, this, &ProgressPlot::exportDialog);
    connect(m_clearButton, &QToolButton::clicked, this, &ProgressPlot::clear);
    auto *tools = new QHBoxLayout;
    tools->addWidget(m_openButton);
    tools->addWidget(m_exportButton);
    tools->addWidget(m_clearButton);
    tools->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(tools);
    layout->addWidget(m_plot, 1);

    m_plot->setMinimumSize(320, 130); // fits a laptop's bottom dock, where the plots sit side by side
    m_plot->setNoAntialiasingOnDrag(true);
    // The fitness axes stack in the layout's first cell, one per objective.
    QCPAxisRect *firstFitness = m_plot->axisRect();
    m_plot->plotLayout()->take(firstFitness);
    m_plot->plotLayout()->simplify();
    auto *margins = new QCPMarginGroup(m_plot); // keeps the plots' edges aligned, stacked or side by side
    m_axes = std::make_unique<FitnessAxes>(m_plot, firstFitness, margins);
    m_plot->plotLayout()->addElement(0, 0, m_axes->column());
    m_countRect = new QCPAxisRect(m_plot);
    m_plot->plotLayout()->addElement(1, 0, m_countRect);
    m_countRect->setMarginGroup(QCP::msAll, margins);
    m_countRect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    m_countRect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    arrangeRects();
    auto iterationTicker = QSharedPointer<QCPAxisTickerFixed>::create();
    iterationTicker->setTickStep(1.0); // whole iterations only, multiples of them on long runs
    iterationTicker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    m_countRect->axis(QCPAxis::atBottom)->setTicker(iterationTicker);

    QFont legendFont = font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.9);
    m_axes->setLegendFont(legendFont);

    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    connect(m_plot, &QCustomPlot::mousePress, this, [this] { m_autoFit = false; });
    connect(m_plot, &QCustomPlot::mouseWheel, this, [this] { m_autoFit = false; });
    connect(m_plot, &QCustomPlot::mouseDoubleClick, this, [this] {
        m_autoFit = true;
        replotNow();
    });
    m_plot->installEventFilter(this);
    retranslate();

    m_replotTimer.setSingleShot(true);
    m_replotTimer.setInterval(kReplotIntervalMs);
    connect(&m_replotTimer, &QTimer::timeout, this, &ProgressPlot::replotNow);
}

ProgressPlot::~ProgressPlot() = default;

void ProgressPlot::retranslate()
{
    m_openButton->setText(tr("Open history…"));
    m_openButton->setToolTip(tr("Add a run from a history CSV (loco optimize --history) or a checkpoint file"));
    m_exportButton->setText(tr("Export…"));
    m_exportButton->setToolTip(tr("Save the plot as PNG, SVG or PDF"));
    m_clearButton->setText(tr("Clear"));
    m_clearButton->setToolTip(tr("Remove every run from the plot"));
    m_axes->update(); // each fitness axis says what it measures
    // The line-style key sits under the x axis, where a short, wide dock has room.
    m_countRect->axis(QCPAxis::atBottom)->setLabel(tr("Iteration · solid: true, dashed: estimated"));
    m_countRect->axis(QCPAxis::atLeft)->setLabel(tr("Evaluations"));
    m_plot->setToolTip(tr("Drag or wheel to zoom; double-click to fit again"));
    m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void ProgressPlot::arrangeRects()
{
    // A wide, short plot (the bottom dock) puts the two plots side by side;
    // a tall one (docked at a side) stacks them.
    const bool sideBySide = m_plot->width() > 2 * m_plot->height();
    QCPLayoutGrid *grid = m_plot->plotLayout();
    if (sideBySide == (grid->columnCount() == 2))
        return;
    grid->take(m_countRect);
    grid->simplify();
    if (sideBySide) {
        grid->addElement(0, 1, m_countRect);
        grid->setColumnStretchFactors({2, 1});
        grid->setRowStretchFactors({1});
    } else {
        grid->addElement(1, 0, m_countRect);
        grid->setRowStretchFactors({2, 1});
        grid->setColumnStretchFactors({1});
    }
}

void ProgressPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

int ProgressPlot::addRun(const QString &name, const QString &settingsText, const RunObjective &objective, int spreadId)
{
    const int id = m_nextId++;
    Run run;
    run.name = name;
    run.settings = settingsText;
    const auto spread = m_spreads.find(spreadId);
    const bool repeat = spread != m_spreads.end();
    run.color = repeat ? spread->second.color : QColor::fromRgb(kPalette[static_cast<std::size_t>(id - 1) % kPalette.size()]);
    if (repeat) {
        run.color.setAlpha(110); // the spread's median is what to read; its repeats stay in the background
        spread->second.members.push_back(id);
    }
    QCPAxisRect *fitnessRect = repeat ? spread->second.rect : m_axes->rectFor(objective);
    const auto graph = [&](QCPAxisRect *rect, Qt::PenStyle style, double width) {
        QCPGraph *g = m_plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
        g->setPen(QPen(run.color, width, style));
        g->setName(name);
        g->removeFromLegend(); // the plot's own legend belongs to the first fitness axis alone
        return g;
    };
    run.best = graph(fitnessRect, Qt::SolidLine, repeat ? 1 : 2);
    if (!repeat)
        run.best->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4)); // a lone first point is visible
    run.mean = graph(fitnessRect, Qt::DashLine, 1);
    run.mean->setVisible(!repeat); // five dashed means would hide the band
    run.trueCount = graph(m_countRect, Qt::SolidLine, 1.5);
    run.estimatedCount = graph(m_countRect, Qt::DashLine, 1.5);
    // One legend entry per run, in its axis's legend (a spread's repeats have
    // the spread's); the axis labels explain the line styles.
    if (!repeat)
        run.best->addToLegend(m_axes->legendOf(fitnessRect));
    run.trueCount->setLineStyle(QCPGraph::lsStepCenter);
    run.estimatedCount->setLineStyle(QCPGraph::lsStepCenter);
    m_runs.emplace(id, std::move(run));
    scheduleReplot();
    return id;
}

int ProgressPlot::addSpread(const QString &name, const QString &settingsText, const RunObjective &objective)
{
    const int id = m_nextId++;
    Spread spread;
    spread.name = name;
    spread.settings = settingsText;
    spread.rect = m_axes->rectFor(objective);
    spread.color = QColor::fromRgb(kPalette[static_cast<std::size_t>(id - 1) % kPalette.size()]);
    const auto graph = [&](double width, Qt::PenStyle style) {
        QCPGraph *g = m_plot->addGraph(spread.rect->axis(QCPAxis::atBottom), spread.rect->axis(QCPAxis::atLeft));
        g->removeFromLegend();
        QColor c = spread.color;
        if (style != Qt::SolidLine)
            c.setAlpha(150);
        g->setPen(QPen(c, width, style));
        g->setName(name);
        g->setLineStyle(QCPGraph::lsStepLeft); // best so far holds until the next improvement
        return g;
    };
    spread.lower = graph(1, Qt::DotLine);
    spread.upper = graph(1, Qt::DotLine);
    spread.median = graph(3, Qt::SolidLine);
    QColor band = spread.color;
    band.setAlpha(55);
    spread.upper->setBrush(band);
    spread.upper->setChannelFillGraph(spread.lower);
    spread.median->addToLegend(m_axes->legendOf(spread.rect));
    m_spreads.emplace(id, std::move(spread));
    scheduleReplot();
    return id;
}

void ProgressPlot::updateSpreads()
{
    for (auto &[id, spread] : m_spreads) {
        std::vector<BestCurve> curves;
        for (const int member : spread.members) {
            const auto run = m_runs.find(member);
            if (run == m_runs.end())
                continue;
            BestCurve curve;
            for (auto it = run->second.best->data()->constBegin(); it != run->second.best->data()->constEnd(); ++it)
                curve.emplace_back(it->key, it->value);
            curves.push_back(std::move(curve));
        }
        const std::vector<SpreadPoint> points = bestSoFarSpread(curves);
        QVector<double> x, lower, median, upper;
        for (const SpreadPoint &p : points) {
            x << p.x;
            lower << p.lowerQuartile;
            median << p.median;
            upper << p.upperQuartile;
        }
        spread.lower->setData(x, lower, true);
        spread.median->setData(x, median, true);
        spread.upper->setData(x, upper, true);
        spread.median->setName(tr("%1: median and quartile band (runs: %2)").arg(spread.name).arg(curves.size()));
    }
}

void ProgressPlot::appendRecord(int id, const ProgressRecord &record)
{
    const auto it = m_runs.find(id);
    if (it == m_runs.end())
        return;
    Run &run = it->second;
    const double x = static_cast<double>(record.trueEvaluations);
    run.best->addData(x, record.bestFitness);
    run.mean->addData(x, record.meanFitness);
    // Counts per iteration need the previous record (or the first iteration).
    if (run.hasLast || record.iteration == 1) {
        const long long trueBefore = run.hasLast ? run.last.trueEvaluations : 0;
        const long long estimatedBefore = run.hasLast ? run.last.estimatedEvaluations : 0;
        run.trueCount->addData(record.iteration, static_cast<double>(record.trueEvaluations - trueBefore));
        run.estimatedCount->addData(record.iteration,
                                    static_cast<double>(record.estimatedEvaluations - estimatedBefore));
    }
    run.last = record;
    run.hasLast = true;
    scheduleReplot();
}

int ProgressPlot::addHistory(const QString &name, const QString &settingsText, const std::vector<ProgressRecord> &records,
                             const RunObjective &objective, int spreadId)
{
    const int id = addRun(name, settingsText, objective, spreadId);
    for (const ProgressRecord &r : records)
        appendRecord(id, r);
    return id;
}

void ProgressPlot::setDocument(StudioDocument *document)
{
    m_document = document;
    connect(document, &StudioDocument::documentReplaced, this, [this, document] {
        clear();
        for (const RunRecord &run : document->runs())
            addHistory(run.name, run.settings, run.history, run.objective);
    });
}

void ProgressPlot::clear()
{
    m_plot->clearGraphs();
    m_runs.clear();
    m_spreads.clear();
    m_axes->clear();
    m_autoFit = true;
    replotNow();
}

std::vector<int> ProgressPlot::runIds() const
{
    std::vector<int> ids;
    for (const auto &entry : m_runs)
        ids.push_back(entry.first);
    return ids;
}

QString ProgressPlot::runName(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? QString() : it->second.name;
}

QString ProgressPlot::runSettings(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? QString() : it->second.settings;
}

QCPGraph *ProgressPlot::bestGraph(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? nullptr : it->second.best;
}

QCPGraph *ProgressPlot::meanGraph(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? nullptr : it->second.mean;
}

QCPGraph *ProgressPlot::trueCountGraph(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? nullptr : it->second.trueCount;
}

QCPGraph *ProgressPlot::estimatedCountGraph(int id) const
{
    const auto it = m_runs.find(id);
    return it == m_runs.end() ? nullptr : it->second.estimatedCount;
}

QCPGraph *ProgressPlot::spreadMedianGraph(int id) const
{
    const auto it = m_spreads.find(id);
    return it == m_spreads.end() ? nullptr : it->second.median;
}

QCPGraph *ProgressPlot::spreadLowerGraph(int id) const
{
    const auto it = m_spreads.find(id);
    return it == m_spreads.end() ? nullptr : it->second.lower;
}

QCPGraph *ProgressPlot::spreadUpperGraph(int id) const
{
    const auto it = m_spreads.find(id);
    return it == m_spreads.end() ? nullptr : it->second.upper;
}

int ProgressPlot::openHistoryFile(const QString &path, QString *error)
{
    std::vector<ProgressRecord> records;
    QString description;
    QJsonObject problem;
    const bool csv = QFileInfo(path).suffix().compare(QLatin1String("csv"), Qt::CaseInsensitive) == 0;
    const bool ok = csv ? loadHistoryCsv(path, records, error)
                        : loadCheckpointHistory(path, records, error, &description, &problem);
    if (!ok)
        return -1;
    if (csv)
        description = tr("history file %1").arg(QDir::toNativeSeparators(path));
    // all:K's scenarios are counted when the checkpoint is of the project's robot.
    int modules = 0;
    if (m_document && m_document->organism()
        && problem.value(QStringLiteral("organism_hash")).toString().toStdString() == m_document->organism()->contentHash())
        modules = m_document->organism()->moduleCount();
    const RunObjective objective = csv ? RunObjective() : RunObjective::fromProblemIdentity(problem, modules);
    const int id = addHistory(QFileInfo(path).completeBaseName(), description, records, objective);
    replotNow();
    return id;
}

bool ProgressPlot::exportTo(const QString &path, int width, int height)
{
    fitAxes();
    return exportPlot(m_plot, path, width, height);
}

void ProgressPlot::openHistoryDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open optimization history"), QString(),
                                                      tr("Histories and checkpoints (*.csv *.ckpt *.json);;All files (*)"));
    if (path.isEmpty())
        return;
    QString error;
    if (openHistoryFile(path, &error) < 0)
        Q_EMIT errorOccurred(error);
}

void ProgressPlot::exportDialog()
{
    QString filter;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QString(),
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"),
                                                      &filter);
    if (path.isEmpty())
        return;
    if (!exportTo(path))
        Q_EMIT errorOccurred(tr("Cannot export the plot to %1 (use .png, .svg or .pdf).").arg(QDir::toNativeSeparators(path)));
}

void ProgressPlot::replotNow()
{
    m_replotTimer.stop();
    m_axes->update();
    updateSpreads();
    fitAxes();
    m_plot->replot(QCustomPlot::rpQueuedRefresh);
}

void ProgressPlot::scheduleReplot()
{
    if (!m_replotTimer.isActive())
        m_replotTimer.start();
}

void ProgressPlot::fitAxes()
{
    if (!m_autoFit)
        return;
    for (int i = 0; i < m_axes->count(); ++i) {
        fit(m_axes->rect(i)->axis(QCPAxis::atBottom), true, 0.02);
        fit(m_axes->rect(i)->axis(QCPAxis::atLeft), false, 0.08);
    }
    fit(m_countRect->axis(QCPAxis::atBottom), false, 0.05);
    fit(m_countRect->axis(QCPAxis::atLeft), true, 0.15);
}

const ProgressPlot::Run *ProgressPlot::runOf(const QCPGraph *graph) const
{
    for (const auto &entry : m_runs) {
        const Run &r = entry.second;
        if (graph == r.best || graph == r.mean || graph == r.trueCount || graph == r.estimatedCount)
            return &r;
    }
    return nullptr;
}

// A spread's legend entry or band: its median and quartiles at that point.
bool ProgressPlot::showSpreadTip(const QPoint &pos, const QPoint &globalPos)
{
    int index = -1;
    auto *graph = m_plot->plottableAt<QCPGraph>(pos, false, &index);
    for (const auto &entry : m_spreads) {
        const Spread &s = entry.second;
        const QCPPlottableLegendItem *item = m_axes->legendItem(s.median);
        const bool onLegend = item && m_axes->isLegendVisible(s.median) && item->rect().contains(pos);
        const bool onGraph = graph == s.median || graph == s.lower || graph == s.upper;
        if (!onLegend && !onGraph)
            continue;
        QString html = QStringLiteral("<b>%1</b>").arg(s.median->name().toHtmlEscaped());
        if (onGraph && index >= 0 && index < s.median->dataCount()) {
            html += QStringLiteral("<br>")
                    + tr("true evaluations %1: median %2, quartiles %3 – %4")
                          .arg(s.median->data()->at(index)->key)
                          .arg(s.median->data()->at(index)->value, 0, 'g', 5)
                          .arg(s.lower->data()->at(index)->value, 0, 'g', 5)
                          .arg(s.upper->data()->at(index)->value, 0, 'g', 5)
                          .toHtmlEscaped();
        }
        if (!s.settings.isEmpty())
            html += QStringLiteral("<br><small>%1</small>").arg(s.settings.toHtmlEscaped());
        QToolTip::showText(globalPos, html, m_plot);
        return true;
    }
    return false;
}

bool ProgressPlot::eventFilter(QObject *watched, QEvent *event)
{
    if (watched == m_plot && event->type() == QEvent::Resize)
        arrangeRects(); // before the plot lays itself out for the new size
    if (watched != m_plot || event->type() != QEvent::ToolTip)
        return QWidget::eventFilter(watched, event);
    const auto *help = static_cast<QHelpEvent *>(event);
    const auto show = [&](const Run &run, const QString &extra) {
        QString html = QStringLiteral("<b>%1</b>").arg(run.name.toHtmlEscaped());
        if (!extra.isEmpty())
            html += QStringLiteral("<br>") + extra.toHtmlEscaped();
        if (!run.settings.isEmpty())
            html += QStringLiteral("<br><small>%1</small>").arg(run.settings.toHtmlEscaped());
        QToolTip::showText(help->globalPos(), html, m_plot);
        return true;
    };
    for (const auto &entry : m_runs) {
        const QCPPlottableLegendItem *item = m_axes->legendItem(entry.second.best);
        if (item && m_axes->isLegendVisible(entry.second.best) && item->rect().contains(help->pos()))
            return show(entry.second, QString());
    }
    if (showSpreadTip(help->pos(), help->globalPos()))
        return true;
    int index = -1;
    if (auto *graph = m_plot->plottableAt<QCPGraph>(help->pos(), false, &index)) {
        if (const Run *run = runOf(graph); run && index >= 0 && index < graph->dataCount()) {
            const auto point = graph->data()->at(index);
            const bool counts = graph->valueAxis() == m_countRect->axis(QCPAxis::atLeft);
            return show(*run, counts ? tr("iteration %1: %2").arg(point->key).arg(point->value)
                                     : tr("true evaluations %1: %2").arg(point->key).arg(point->value, 0, 'g', 6));
        }
    }
    return QWidget::eventFilter(watched, event); // the plot's own hint
}

} // namespace loco
