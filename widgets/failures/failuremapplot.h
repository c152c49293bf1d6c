#pragma once

#include "failurematrix.h"

#include "plot/qcustomplotheader.h"

namespace loco {

// The failure matrix as a labelled heat map: one column per gait, one row per
// scenario (healthy on top), each cell coloured by its fitness on the scale
// at the right and, while cells are big enough to read, labelled with it.
// The worst scenario of each column is framed. Hovering a cell names the
// failed modules; clicking it emits cellActivated.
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

    // Short row label ("healthy", "2+4") and long description ("module 2
    // stuck at 0 rad, module 4 limp") of a scenario.
    static QString scenarioLabel(const FailureScenario &scenario);
    static QString scenarioDescription(const FailureScenario &scenario);

Q_SIGNALS:
    void cellActivated(int gait, int scenario);

protected:
    void changeEvent(QEvent *event) override;
    bool event(QEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    void retranslate();
    void rebuildItems();
    void updateCellTextVisibility();

    FailureMatrix m_matrix;
    QCPColorScale *m_scale = nullptr;
    std::vector<QCPItemText *> m_cellTexts;
    bool m_cellTextsVisible = false;
    QPoint m_pressPos;
};

} // namespace loco
