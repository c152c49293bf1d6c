// SPDX-License-Identifier: GPL-3.0-or-later
#include "failuremapplot.h"

#include "plot/axislabelwrapper.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

// Cell labels need this many pixels of height to be read.
constexpr double kMinLabelledCellHeight = 14;
// Rows with a tick label at most: beyond it every n-th row is labelled.
constexpr int kMaxRowLabels = 30;
// Pixels kept free between two column headers.
constexpr int kLabelGap = 8;
// Layout passes after the first that may re-fit the labels (each fit can
// change the sizes the next one sees; two settle every case seen).
constexpr int kFitPasses = 3;

// Low fitness red, middling amber, high green: a bad cell stands out.
QCPColorGradient fitnessGradient()
{
    QCPColorGradient gradient;
    gradient.clearColorStops();
    gradient.setColorStopAt(0.0, QColor(0xb2, 0x18, 0x2b));
    gradient.setColorStopAt(0.5, QColor(0xfe, 0xe0, 0x8b));
    gradient.setColorStopAt(1.0, QColor(0x1a, 0x98, 0x50));
    gradient.setColorInterpolation(QCPColorGradient::ciRGB);
    return gradient;
}

QCPRange fitnessRange(const FailureMatrix &matrix)
{
    double low = 0, high = 0;
    bool any = false;
    for (const auto &column : matrix.fitness)
        for (const double f : column) {
            if (!std::isfinite(f))
                continue;
            low = any ? std::min(low, f) : f;
            high = any ? std::max(high, f) : f;
            any = true;
        }
    if (!any)
        return QCPRange(0, 1);
    if (high - low < 1e-9)
        return QCPRange(low - 0.01, high + 0.01);
    return QCPRange(low, high);
}

int healthyScenario(const FailureMatrix &matrix)
{
    for (std::size_t s = 0; s < matrix.scenarios.size(); ++s)
        if (matrix.scenarios[s].isHealthy())
            return static_cast<int>(s);
    return -1;
}

} // namespace

FailureMapPlot::FailureMapPlot(QWidget *parent) : QCustomPlot(parent)
{
    m_scale = new QCPColorScale(this);
    m_scale->setType(QCPAxis::atRight);
    m_scale->setGradient(fitnessGradient());
    m_scale->setBarWidth(12);
    plotLayout()->addElement(0, 1, m_scale);
    // The scale's bar spans exactly the cells.
    auto *margins = new QCPMarginGroup(this);
    axisRect()->setMarginGroup(QCP::msTop | QCP::msBottom, margins);
    m_scale->setMarginGroup(QCP::msTop | QCP::msBottom, margins);

    // Gait names over the columns, scenarios down the side, healthy on top.
    xAxis->setVisible(false);
    xAxis2->setVisible(true);
    xAxis2->setTicker(QSharedPointer<QCPAxisTickerText>::create());
    xAxis2->setTickLength(0, 0);
    xAxis2->setSubTicks(false);
    xAxis2->grid()->setVisible(false);
    yAxis->setTicker(QSharedPointer<QCPAxisTickerText>::create());
    yAxis->setRangeReversed(true);
    yAxis->setTickLength(0, 0);
    yAxis->setSubTicks(false);
    yAxis->grid()->setVisible(false);
    axisRect()->setBackground(palette().color(QPalette::Base));

    // The key of numbered columns, under the cells (in the layout only when needed).
    m_key = new QCPTextElement(this);
    m_key->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
    m_key->setFont(xAxis2->tickLabelFont()); // read like the headers it explains
    m_key->setLayer(QStringLiteral("axes"));
    m_key->setVisible(false);

    connect(this, &QCustomPlot::afterLayout, this, &FailureMapPlot::updateCellTextVisibility);
    setMouseTracking(true);
    setMinimumSize(240, 180);
    retranslate();
    clearMatrix();
}

void FailureMapPlot::clearMatrix()
{
    setMatrix(FailureMatrix());
}

void FailureMapPlot::setMatrix(const FailureMatrix &matrix)
{
    m_matrix = matrix;
    rebuildItems();
    replot(QCustomPlot::rpQueuedReplot);
}

void FailureMapPlot::rebuildItems()
{
    clearItems();
    m_cellTexts.clear();
    const int gaits = static_cast<int>(m_matrix.fitness.size());
    const int scenarios = static_cast<int>(m_matrix.scenarios.size());
    const QCPRange range = fitnessRange(m_matrix);
    QCPColorGradient gradient = fitnessGradient();
    m_scale->setDataRange(range);

    for (int g = 0; g < gaits; ++g)
        for (int s = 0; s < scenarios && s < static_cast<int>(m_matrix.fitness[g].size()); ++s) {
            const double f = m_matrix.fitness[g][s];
            const QColor fill = std::isfinite(f) ? QColor(gradient.color(f, range)) : QColor(Qt::lightGray);
            auto *cell = new QCPItemRect(this);
            cell->topLeft->setCoords(g - 0.5, s - 0.5);
            cell->bottomRight->setCoords(g + 0.5, s + 0.5);
            cell->setPen(QPen(palette().color(QPalette::Base), 1));
            cell->setBrush(fill);
            cell->setSelectable(false);
            auto *text = new QCPItemText(this);
            text->position->setCoords(g, s);
            text->setText(std::isfinite(f) ? QString::number(f, 'f', 3) : QStringLiteral("–"));
            text->setColor(fill.lightnessF() > 0.55 ? Qt::black : Qt::white);
            text->setSelectable(false);
            m_cellTexts.push_back(text);
        }
    // The worst case of each column, framed over its neighbours' borders.
    const std::vector<int> worst = worstScenarios();
    for (int g = 0; g < gaits; ++g) {
        if (worst[static_cast<std::size_t>(g)] < 0)
            continue;
        const int s = worst[static_cast<std::size_t>(g)];
        auto *frame = new QCPItemRect(this);
        frame->topLeft->setCoords(g - 0.46, s - 0.46);
        frame->bottomRight->setCoords(g + 0.46, s + 0.46);
        frame->setPen(QPen(palette().color(QPalette::Text), 2.5));
        frame->setBrush(Qt::NoBrush);
        frame->setSelectable(false);
    }

    // The names until the layout says whether they fit (fitColumnLabels).
    m_columnLabels.clear();
    auto columns = qSharedPointerCast<QCPAxisTickerText>(xAxis2->ticker());
    columns->clear();
    for (int g = 0; g < gaits; ++g) {
        m_columnLabels << (g < static_cast<int>(m_matrix.gaitNames.size()) ? m_matrix.gaitNames[static_cast<std::size_t>(g)]
                                                                           : QString::number(g + 1));
        columns->addTick(g, m_columnLabels.back());
    }
    auto rows = qSharedPointerCast<QCPAxisTickerText>(yAxis->ticker());
    rows->clear();
    const int every = std::max(1, (scenarios + kMaxRowLabels - 1) / kMaxRowLabels);
    for (int s = 0; s < scenarios; s += every)
        rows->addTick(s, scenarioLabel(m_matrix.scenarios[static_cast<std::size_t>(s)]));
    xAxis->setRange(-0.5, std::max(1, gaits) - 0.5);
    xAxis2->setRange(xAxis->range());
    yAxis->setRange(-0.5, std::max(1, scenarios) - 0.5);
    m_scale->setVisible(gaits > 0);
    m_cellTextsVisible = false;
}

void FailureMapPlot::updateCellTextVisibility()
{
    const double cellHeight = std::abs(yAxis->coordToPixel(1) - yAxis->coordToPixel(0));
    const double cellWidth = std::abs(xAxis->coordToPixel(1) - xAxis->coordToPixel(0));
    m_cellTextsVisible = cellHeight >= kMinLabelledCellHeight && cellWidth >= 40;
    for (QCPItemText *text : m_cellTexts)
        text->setVisible(m_cellTextsVisible);
}

void FailureMapPlot::updateLayout()
{
    QCustomPlot::updateLayout();
    for (int pass = 0; pass < kFitPasses && fitLabels(); ++pass)
        QCustomPlot::updateLayout();
}

bool FailureMapPlot::fitLabels()
{
    const bool titles = fitAxisTitles();
    const bool columns = fitColumnLabels();
    return titles || columns;
}

// The scale's title and the rows' title run along their axes: wrapped to
// the axis's length, they are read whole in a short dock.
bool FailureMapPlot::fitAxisTitles()
{
    bool changed = false;
    auto fit = [&changed](QCPAxis *axis, const QString &title, int length) {
        // Wrapped to the axis's own length (fitAxisTitles runs in the map's layout passes).
        const QString wrapped = length > 0 ? AxisLabelWrapper::wrapped(axis, title, length) : title;
        if (wrapped != axis->label()) {
            axis->setLabel(wrapped);
            changed = true;
        }
    };
    fit(m_scale->axis(), scaleTitle(), m_scale->rect().height());
    fit(yAxis, rowsTitle(), axisRect()->height());
    return changed;
}

// Names head the columns while each fits its column with a gap to the next;
// otherwise numbers do (every n-th when even they would touch), and the key
// under the map, wrapped to its width, names each number.
bool FailureMapPlot::fitColumnLabels()
{
    const int gaits = static_cast<int>(m_matrix.fitness.size());
    QStringList names;
    for (int g = 0; g < gaits; ++g)
        names << (g < static_cast<int>(m_matrix.gaitNames.size()) ? m_matrix.gaitNames[static_cast<std::size_t>(g)]
                                                                  : QString::number(g + 1));
    const QFontMetrics metrics(xAxis2->tickLabelFont());
    const double pitch = gaits > 0 ? std::abs(xAxis->coordToPixel(1) - xAxis->coordToPixel(0)) : 0;
    auto fits = [&](const QString &text, int columns) {
        return metrics.boundingRect(text).width() + kLabelGap <= columns * pitch;
    };
    bool namesFit = true;
    for (const QString &name : names)
        namesFit = namesFit && fits(name, 1);
    QStringList labels;
    QStringList entries;
    if (namesFit || pitch <= 0) {
        labels = names;
    } else {
        int step = 1;
        while (step < gaits && !fits(QString::number(gaits), step))
            ++step;
        for (int g = 0; g < gaits; ++g) {
            labels << (g % step == 0 ? QString::number(g + 1) : QString());
            entries << tr("%1: %2").arg(g + 1).arg(names[g]);
        }
    }
    bool changed = false;
    if (labels != m_columnLabels) {
        m_columnLabels = labels;
        auto columns = qSharedPointerCast<QCPAxisTickerText>(xAxis2->ticker());
        columns->clear();
        for (int g = 0; g < gaits; ++g)
            columns->addTick(g, labels[g]);
        changed = true;
    }

    QString key;
    if (!entries.isEmpty()) {
        const QFontMetrics keyMetrics(m_key->font());
        const QMargins margins = m_key->margins();
        const int width = std::max(40, axisRect()->outerRect().width() - margins.left() - margins.right());
        QStringList lines;
        QString line;
        for (QString entry : entries) {
            entry = keyMetrics.elidedText(entry, Qt::ElideRight, width);
            const QString longer = line.isEmpty() ? entry : line + QStringLiteral("    ") + entry;
            if (!line.isEmpty() && keyMetrics.horizontalAdvance(longer) > width) {
                lines << line;
                line = entry;
            } else {
                line = longer;
            }
        }
        lines << line;
        key = lines.join(QLatin1Char('\n'));
    }
    const bool inLayout = plotLayout()->rowCount() > 1 && plotLayout()->element(1, 0) == m_key;
    if (!key.isEmpty() && !inLayout) {
        plotLayout()->addElement(1, 0, m_key);
        m_key->setVisible(true);
        changed = true;
    } else if (key.isEmpty() && inLayout) {
        plotLayout()->take(m_key);
        plotLayout()->simplify();
        m_key->setVisible(false);
        changed = true;
    }
    if (key != m_key->text()) {
        m_key->setText(key);
        changed = true;
    }
    return changed;
}

QString FailureMapPlot::columnKey() const
{
    return m_key->visible() ? m_key->text() : QString();
}

QRect FailureMapPlot::columnKeyRect() const
{
    return m_key->visible() ? m_key->outerRect() : QRect();
}

int FailureMapPlot::columnAt(const QPoint &pos) const
{
    const QRect cells = axisRect()->rect();
    if (pos.y() >= cells.top() || pos.y() < axisRect()->outerRect().top() || pos.x() < cells.left()
        || pos.x() > cells.right())
        return -1;
    const long g = std::lround(xAxis->pixelToCoord(pos.x()));
    return g >= 0 && g < static_cast<long>(m_matrix.gaitNames.size()) ? static_cast<int>(g) : -1;
}

std::vector<int> FailureMapPlot::worstScenarios() const
{
    std::vector<int> worst;
    for (const auto &column : m_matrix.fitness) {
        int at = -1;
        for (std::size_t s = 0; s < column.size() && s < m_matrix.scenarios.size(); ++s)
            if (std::isfinite(column[s]) && (at < 0 || column[s] < column[static_cast<std::size_t>(at)]))
                at = static_cast<int>(s);
        worst.push_back(at);
    }
    return worst;
}

bool FailureMapPlot::cellAt(const QPoint &pos, int &gait, int &scenario) const
{
    if (!axisRect()->rect().contains(pos))
        return false;
    const long g = std::lround(xAxis->pixelToCoord(pos.x()));
    const long s = std::lround(yAxis->pixelToCoord(pos.y()));
    if (g < 0 || g >= static_cast<long>(m_matrix.fitness.size()) || s < 0
        || s >= static_cast<long>(m_matrix.scenarios.size())
        || s >= static_cast<long>(m_matrix.fitness[static_cast<std::size_t>(g)].size()))
        return false;
    gait = static_cast<int>(g);
    scenario = static_cast<int>(s);
    return true;
}

QPoint FailureMapPlot::cellCentre(int gait, int scenario) const
{
    return QPoint(static_cast<int>(std::lround(xAxis->coordToPixel(gait))),
                  static_cast<int>(std::lround(yAxis->coordToPixel(scenario))));
}

QString FailureMapPlot::cellToolTip(int gait, int scenario) const
{
    if (gait < 0 || gait >= static_cast<int>(m_matrix.fitness.size()) || scenario < 0
        || scenario >= static_cast<int>(m_matrix.scenarios.size()))
        return {};
    const auto &column = m_matrix.fitness[static_cast<std::size_t>(gait)];
    const double f = column[static_cast<std::size_t>(scenario)];
    QString tip = tr("Gait: %1").arg(m_matrix.gaitNames[static_cast<std::size_t>(gait)]) + QLatin1Char('\n')
                  + scenarioDescription(m_matrix.scenarios[static_cast<std::size_t>(scenario)]) + QLatin1Char('\n')
                  + tr("Fitness: %1 module lengths").arg(f, 0, 'f', 4);
    const int healthy = healthyScenario(m_matrix);
    const double h = healthy >= 0 ? column[static_cast<std::size_t>(healthy)] : 0;
    if (healthy >= 0 && healthy != scenario && std::abs(h) > 1e-12)
        tip += QLatin1Char('\n') + tr("%1 % of the healthy robot's").arg(100.0 * f / h, 0, 'f', 0);
    if (worstScenarios()[static_cast<std::size_t>(gait)] == scenario)
        tip += QLatin1Char('\n') + tr("The worst case of this gait.");
    tip += QLatin1Char('\n') + tr("Click to play it in the 3D view.");
    return tip;
}

QString FailureMapPlot::scenarioLabel(const FailureScenario &scenario)
{
    if (scenario.isHealthy())
        return tr("healthy");
    // The thesis's stuck at 0 is the bare id; other modes say theirs (a
    // library of several modes has a row per module and mode).
    QStringList ids;
    for (const auto &[id, failure] : scenario.failures()) {
        if (failure.health == ModuleHealth::Stuck && failure.value == 0)
            ids << QString::number(id);
        else if (failure.health == ModuleHealth::Stuck)
            ids << tr("%1 stuck").arg(id);
        else if (failure.health == ModuleHealth::Limp)
            ids << tr("%1 limp").arg(id);
        else
            ids << tr("%1 weak").arg(id);
    }
    return ids.join(QLatin1Char('+'));
}

QString FailureMapPlot::scenarioDescription(const FailureScenario &scenario)
{
    if (scenario.isHealthy())
        return tr("No module failed");
    QStringList parts;
    for (const auto &[id, failure] : scenario.failures()) {
        switch (failure.health) {
        case ModuleHealth::Stuck:
            parts << tr("module %1 stuck at %2 rad").arg(id).arg(failure.value, 0, 'g', 3);
            break;
        case ModuleHealth::Limp:
            parts << tr("module %1 limp").arg(id);
            break;
        case ModuleHealth::Weak:
            parts << tr("module %1 weak (%2 % torque)").arg(id).arg(100.0 * failure.value, 0, 'f', 0);
            break;
        case ModuleHealth::Healthy:
            break;
        }
    }
    return tr("Failed: %1").arg(parts.join(QStringLiteral(", ")));
}

bool FailureMapPlot::event(QEvent *event)
{
    if (event->type() == QEvent::ToolTip) {
        auto *help = static_cast<QHelpEvent *>(event);
        int g = 0, s = 0;
        if (cellAt(help->pos(), g, s))
            QToolTip::showText(help->globalPos(), cellToolTip(g, s), this);
        else if (const int column = columnAt(help->pos()); column >= 0)
            QToolTip::showText(help->globalPos(), m_matrix.gaitNames[static_cast<std::size_t>(column)], this);
        else
            QToolTip::hideText();
        return true;
    }
    return QCustomPlot::event(event);
}

void FailureMapPlot::mousePressEvent(QMouseEvent *event)
{
    m_pressPos = event->pos();
    QCustomPlot::mousePressEvent(event);
}

void FailureMapPlot::mouseReleaseEvent(QMouseEvent *event)
{
    QCustomPlot::mouseReleaseEvent(event);
    int g = 0, s = 0;
    if (event->button() == Qt::LeftButton && (event->pos() - m_pressPos).manhattanLength() < 5
        && cellAt(event->pos(), g, s))
        Q_EMIT cellActivated(g, s);
}

void FailureMapPlot::retranslate()
{
    // Whole here; the layout wraps them to the space they get.
    m_scale->axis()->setLabel(scaleTitle());
    yAxis->setLabel(rowsTitle());
    if (!m_matrix.isEmpty())
        rebuildItems(); // row labels and tooltips speak the language
    replot(QCustomPlot::rpQueuedReplot);
}

QString FailureMapPlot::scaleTitle()
{
    return tr("fitness (Eq. 4.1, module lengths)");
}

QString FailureMapPlot::rowsTitle()
{
    return tr("failed modules (stuck at 0)");
}

void FailureMapPlot::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QCustomPlot::changeEvent(event);
}

} // namespace loco
