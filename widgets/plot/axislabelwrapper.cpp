// SPDX-License-Identifier: GPL-3.0-or-later
#include "axislabelwrapper.h"

#include "qcustomplotheader.h"

#include <algorithm>

namespace loco {

AxisLabelWrapper::AxisLabelWrapper(QCustomPlot *plot) : QObject(plot), m_plot(plot)
{
    // After each layout the axis rects have their sizes; a vertical axis's
    // label changes only the width of the margin beside it, never the
    // axis's length, so fitting once more settles.
    connect(plot, &QCustomPlot::afterLayout, this, &AxisLabelWrapper::fit);
}

QString AxisLabelWrapper::wrapped(const QCPAxis *axis, const QString &label, int width)
{
    const QFontMetrics metrics(axis->labelFont());
    const QStringList words = QString(label).replace(QLatin1Char('\n'), QLatin1Char(' ')).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    QStringList lines;
    for (const QString &word : words) {
        if (!lines.isEmpty() && metrics.horizontalAdvance(lines.back() + QLatin1Char(' ') + word) <= width)
            lines.back() += QLatin1Char(' ') + word;
        else
            lines << word;
    }
    return lines.join(QLatin1Char('\n'));
}

void AxisLabelWrapper::fit()
{
    bool changed = false;
    for (QCPAxisRect *rect : m_plot->axisRects()) {
        for (QCPAxis *axis : rect->axes()) {
            if (!axis->visible() || axis->label().isEmpty())
                continue;
            // The label is centred on its axis and may run into the margins, not past the plot.
            const bool vertical = axis->orientation() == Qt::Vertical;
            const int centre = vertical ? rect->center().y() : rect->center().x();
            const int room = 2 * std::min(centre, (vertical ? m_plot->height() : m_plot->width()) - centre);
            const QString label = wrapped(axis, axis->label(), room);
            if (label != axis->label()) {
                axis->setLabel(label);
                changed = true;
            }
        }
    }
    if (changed)
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

} // namespace loco
