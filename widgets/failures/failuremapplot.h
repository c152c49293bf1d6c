// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurematrix.h"

#include "plot/qcustomplotheader.h"

namespace loco {

// The failure matrix as a labelled heat map: one column per gait, one row per
// scenario (healthy on top), each cell coloured by its fitness on the scale
// at the right and, while cells are big enough to read, labelled with it.
// The worst scenario of each column is framed. Hovering a cell names the
// failed modules; clicking it emits cellActivated. Gait names head the
// columns while each fits its column; otherwise the columns are numbered
// and a key under the map names them (hovering a header names its gait).
// The colour scale's title wraps to the scale's height. Both are fitted on
// every layout, so a narrow dock, a long name or Czech stay legible.
class FailureMapPlot final : public QCustomPlot
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FailureMapPlot)

public:
    explicit FailureMapPlot(QWidget *parent = nullptr);

    void setMatrix(const FailureMatrix &matrix);
    void clearMatrix();
    const FailureMatrix &matrix() const { return m_matrix; }

    // The cell under a widget position, or false outside every cell.
    bool cellAt(const QPoint &pos, int &gait, int &scenario) const;
    // The centre of a cell in widget coordinates (for tests and tooltips).
    QPoint cellCentre(int gait, int scenario) const;
    // What the tooltip of a cell says; empty for no cell.
    QString cellToolTip(int gait, int scenario) const;
    // The row of each column with the lowest fitness (-1 for an empty one).
    std::vector<int> worstScenarios() const;
    // Fitness written into the cells (false when they are too small to read).
    bool showsCellValues() const { return m_cellTextsVisible; }

    // What heads each column (a name, a number or "" between numbers), the
    // key under the map ("" when the names head the columns), and the
    // colour scale, whose axis label is the title as laid out.
    QStringList columnLabels() const { return m_columnLabels; }
    QString columnKey() const;
    QRect columnKeyRect() const; // where the key is drawn; empty without one
    QCPColorScale *colorScale() const { return m_scale; }
    // The colour scale's and the rows' titles, whole (the axes show them wrapped).
    static QString scaleTitle();
    static QString rowsTitle();

    // Short row label ("healthy", "2+4") and long description ("module 2
    // stuck at 0 rad, module 4 limp") of a scenario.
    static QString scenarioLabel(const FailureScenario &scenario);
    static QString scenarioDescription(const FailureScenario &scenario);

Q_SIGNALS:
    void cellActivated(int gait, int scenario);

protected:
    void changeEvent(QEvent *event) override;
    void updateLayout() override;
    bool event(QEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    void retranslate();
    void rebuildItems();
    void updateCellTextVisibility();
    bool fitLabels();
    bool fitAxisTitles();
    bool fitColumnLabels();
    int columnAt(const QPoint &pos) const; // the column whose header is at pos, -1: none

    FailureMatrix m_matrix;
    QCPColorScale *m_scale = nullptr;
    QCPTextElement *m_key = nullptr;        // in the layout only while the columns are numbered
    QStringList m_columnLabels;
    std::vector<QCPItemText *> m_cellTexts;
    bool m_cellTextsVisible = false;
    QPoint m_pressPos;
};

} // namespace loco
