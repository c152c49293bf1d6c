// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QCPAxis;
class QCustomPlot;

namespace loco {

// Keeps a plot's axis labels inside the plot: a label longer than the room
// its axis has (a short plot in a laptop's dock, a longer Czech label) is
// broken at spaces into as many lines as it needs, and joined again when
// there is room. Labels are still set with QCPAxis::setLabel() as usual.
class AxisLabelWrapper final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(AxisLabelWrapper)

public:
    // Watches `plot` (and belongs to it).
    explicit AxisLabelWrapper(QCustomPlot *plot);

    // `label` (one line or wrapped) in lines of at most `width` pixels of `axis`'s label font.
    static QString wrapped(const QCPAxis *axis, const QString &label, int width);

private:
    void fit();

    QCustomPlot *m_plot;
};

} // namespace loco
