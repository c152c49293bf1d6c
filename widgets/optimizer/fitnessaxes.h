// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/runobjective.h"

#include <QCoreApplication>
#include <QFont>
#include <QPoint>
#include <QString>

#include <optional>
#include <vector>

class QCPAbstractPlottable;
class QCPAxisRect;
class QCPLayoutGrid;
class QCPLegend;
class QCPMarginGroup;
class QCPPlottableLegendItem;
class QCPTextElement;
class QCustomPlot;

namespace loco {

// The Progress plot's fitness axes: one per objective (RunObjective), so a
// sum over 7 failure scenarios never shares an axis with one healthy run's
// fitness. They stack in one column of the plot; each has its own legend of
// the runs drawn on it and, over it, a line that says what its values
// measure ("Sum of Eq. 4.1 over 7 scenarios · forward · a = 1, b = 2 ·
// 10 s"): read across, it stays legible however many axes share the
// height, where a vertical label would run into the next axis. The first
// axis is always there; the others come with the first run that needs them
// and go with clear().
class FitnessAxes final
{
    Q_DECLARE_TR_FUNCTIONS(FitnessAxes)
    Q_DISABLE_COPY_MOVE(FitnessAxes)

public:
    // `first` (taken out of any layout) becomes the first axis; column()
    // is the element to place in the plot's layout.
    FitnessAxes(QCustomPlot *plot, QCPAxisRect *first, QCPMarginGroup *margins);
    ~FitnessAxes();

    QCPLayoutGrid *column() const { return m_column; }
    // The axis that draws `objective`'s values, made when none does yet.
    QCPAxisRect *rectFor(const RunObjective &objective);
    QCPLegend *legendOf(const QCPAxisRect *rect) const;
    int count() const { return static_cast<int>(m_axes.size()); }
    QCPAxisRect *rect(int index) const { return m_axes[static_cast<std::size_t>(index)].rect; }
    // The line over `rect` that says what it draws ("" before its first run).
    QString descriptionOf(const QCPAxisRect *rect) const;
    // The legend entry of `plottable` in any of the legends, or nullptr.
    QCPPlottableLegendItem *legendItem(const QCPAbstractPlottable *plottable) const;
    bool isLegendVisible(const QCPAbstractPlottable *plottable) const;

    // Back to the first axis alone, with no objective (the graphs are gone).
    void clear();
    // Legends show when they list a run; labels in the current language.
    void update();
    void setLegendFont(const QFont &font);

    // What values of `objective` are: "Eq. 4.1" or "Mean of Eq. 4.1 over 6 scenarios".
    static QString measureText(const RunObjective &objective);
    // Its task, weights and simulated time: "forward · a = 1, b = 2 · 10 s".
    static QString detailText(const RunObjective &objective);

private:
    struct Axis
    {
        std::optional<RunObjective> objective; // none until a run is drawn on it
        QCPTextElement *title = nullptr; // over the rect: what it draws
        QCPAxisRect *rect = nullptr;
        QCPLegend *legend = nullptr;
    };

    static QString taskMeasure(Task task); // "Eq. 4.1", "the turning fitness (left)"
    void setUp(Axis &axis) const;
    void add(Axis &axis); // its title and rect at the bottom of the column
    static QString description(const Axis &axis);

    QCustomPlot *m_plot;
    QCPMarginGroup *m_margins;
    QCPLayoutGrid *m_column = nullptr;
    std::vector<Axis> m_axes;
    QFont m_legendFont;
};

} // namespace loco
