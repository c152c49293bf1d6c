// SPDX-License-Identifier: GPL-3.0-or-later
#include "fitnessaxes.h"

#include "plot/qcustomplotheader.h"

namespace loco {

FitnessAxes::FitnessAxes(QCustomPlot *plot, QCPAxisRect *first, QCPMarginGroup *margins)
    : m_plot(plot), m_margins(margins), m_column(new QCPLayoutGrid)
{
    m_column->setRowSpacing(0);
    Axis axis;
    axis.rect = first;
    axis.legend = plot->legend; // the plot's own legend sits in its first axis rect
    add(axis);
}

void FitnessAxes::add(Axis &axis)
{
    axis.title = new QCPTextElement(m_plot);
    QFont font = m_legendFont;
    font.setBold(true);
    axis.title->setFont(font);
    axis.title->setTextColor(QColor(0x33, 0x33, 0x33));
    axis.title->setTextFlags(Qt::AlignLeft | Qt::AlignVCenter);
    axis.title->setMargins(QMargins(6, 4, 6, 0));
    const int row = m_column->elementCount() == 0 ? 0 : m_column->rowCount();
    m_column->addElement(row, 0, axis.title);
    m_column->addElement(row + 1, 0, axis.rect);
    setUp(axis);
    m_axes.push_back(axis);
}

FitnessAxes::~FitnessAxes() = default; // the plot owns the rects and legends

void FitnessAxes::setUp(Axis &axis) const
{
    axis.rect->setMarginGroup(QCP::msAll, m_margins);
    axis.rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
    axis.rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
    axis.legend->setFont(m_legendFont);
    axis.legend->setBrush(QColor(255, 255, 255, 210));
    axis.legend->setVisible(false);
    axis.rect->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
}

QCPAxisRect *FitnessAxes::rectFor(const RunObjective &objective)
{
    for (Axis &axis : m_axes) {
        if (!axis.objective)
            axis.objective = objective; // the first run's
        if (axis.objective->sameMeasure(objective))
            return axis.rect;
    }
    Axis axis;
    axis.objective = objective;
    axis.rect = new QCPAxisRect(m_plot);
    axis.legend = new QCPLegend;
    axis.rect->insetLayout()->addElement(axis.legend, Qt::AlignTop | Qt::AlignLeft);
    axis.legend->setLayer(QStringLiteral("legend"));
    add(axis);
    update();
    return axis.rect;
}

QCPLegend *FitnessAxes::legendOf(const QCPAxisRect *rect) const
{
    for (const Axis &axis : m_axes)
        if (axis.rect == rect)
            return axis.legend;
    return m_axes.front().legend;
}

QString FitnessAxes::descriptionOf(const QCPAxisRect *rect) const
{
    for (const Axis &axis : m_axes)
        if (axis.rect == rect)
            return description(axis);
    return QString();
}

QCPPlottableLegendItem *FitnessAxes::legendItem(const QCPAbstractPlottable *plottable) const
{
    for (const Axis &axis : m_axes)
        if (QCPPlottableLegendItem *item = axis.legend->itemWithPlottable(plottable))
            return item;
    return nullptr;
}

bool FitnessAxes::isLegendVisible(const QCPAbstractPlottable *plottable) const
{
    for (const Axis &axis : m_axes)
        if (axis.legend->itemWithPlottable(plottable))
            return axis.legend->realVisibility();
    return false;
}

void FitnessAxes::clear()
{
    while (m_axes.size() > 1) {
        m_column->remove(m_axes.back().title);
        m_column->remove(m_axes.back().rect); // deletes the rect, its axes and its legend
        m_axes.pop_back();
    }
    m_column->simplify();
    m_axes.front().objective.reset();
    update();
}

void FitnessAxes::setLegendFont(const QFont &font)
{
    m_legendFont = font;
    QFont bold = font;
    bold.setBold(true);
    for (const Axis &axis : m_axes) {
        axis.legend->setFont(font);
        axis.title->setFont(bold);
    }
}

void FitnessAxes::update()
{
    for (const Axis &axis : m_axes) {
        axis.legend->setVisible(axis.legend->itemCount() > 0); // no empty box before the first run
        axis.title->setText(description(axis));
        axis.rect->axis(QCPAxis::atLeft)->setLabel(tr("Fitness"));
        // The line-style key sits under the x axis, where a short, wide dock has room.
        axis.rect->axis(QCPAxis::atBottom)->setLabel(tr("True evaluations · solid: best, dashed: mean"));
    }
}

QString FitnessAxes::description(const Axis &axis)
{
    if (!axis.objective)
        return QString();
    return tr("%1 · %2").arg(measureText(*axis.objective), detailText(*axis.objective));
}

QString FitnessAxes::taskMeasure(Task task)
{
    switch (task) {
    case Task::Forward: return tr("Eq. 4.1");
    case Task::Backward: return tr("Eq. 4.1 backwards");
    case Task::RotateLeft: return tr("the turning fitness (left)");
    case Task::RotateRight: return tr("the turning fitness (right)");
    }
    return tr("Eq. 4.1");
}

QString FitnessAxes::measureText(const RunObjective &o)
{
    if (!o.recorded)
        return tr("Fitness (what it measures was not recorded)");
    const QString measure = taskMeasure(o.task);
    if (!o.training)
        return tr("Fitness: %1").arg(measure);
    if (o.scenarios <= 0) {
        const QString failures = QString::fromStdString(o.failures);
        switch (o.aggregate) {
        case FailureTraining::Aggregate::Sum: return tr("Sum of %1 over the scenarios of %2").arg(measure, failures);
        case FailureTraining::Aggregate::Mean: return tr("Mean of %1 over the scenarios of %2").arg(measure, failures);
        case FailureTraining::Aggregate::Min: return tr("Worst %1 of the scenarios of %2").arg(measure, failures);
        }
    }
    // One scenario apart, so that English reads "4 scenarios" with no
    // English catalogue; Czech has its plural forms for %n.
    const int n = o.scenarios;
    switch (o.aggregate) {
    case FailureTraining::Aggregate::Sum:
        return (n == 1 ? tr("Sum of %1 over 1 scenario") : tr("Sum of %1 over %n scenarios", nullptr, n)).arg(measure);
    case FailureTraining::Aggregate::Mean:
        return (n == 1 ? tr("Mean of %1 over 1 scenario") : tr("Mean of %1 over %n scenarios", nullptr, n)).arg(measure);
    case FailureTraining::Aggregate::Min:
        return (n == 1 ? tr("Worst %1 of 1 scenario") : tr("Worst %1 of %n scenarios", nullptr, n)).arg(measure);
    }
    return measure;
}

QString FitnessAxes::detailText(const RunObjective &o)
{
    if (!o.recorded)
        return tr("read from a file that does not say");
    return tr("%1 · a = %2, b = %3 · %4 s")
        .arg(QString::fromStdString(std::string(taskName(o.task))))
        .arg(o.weights.a, 0, 'g', 4)
        .arg(o.weights.b, 0, 'g', 4)
        .arg(o.seconds, 0, 'g', 4);
}

} // namespace loco
