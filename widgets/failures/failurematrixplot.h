#pragma once

#include "failurematrix.h"

#include "plot/qcustomplotheader.h"

namespace loco {

// The failure matrix as in thesis Figs. 4.11–4.13: one column per gait,
// one dot per scenario at its fitness, coloured by how many modules failed
// (0 green, 1 orange, 2 red, 3+ dark red), with a legend.
class FailureMatrixPlot final : public QCustomPlot
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FailureMatrixPlot)

public:
    static constexpr int kMaxFailedShown = 3; // counts above share the last colour (and graph)

    explicit FailureMatrixPlot(QWidget *parent = nullptr);

    void setMatrix(const FailureMatrix &matrix);
    void clearMatrix();
    const FailureMatrix &matrix() const { return m_matrix; }

    // The graph holding the dots of scenarios with `failed` failed modules.
    QCPGraph *graphForFailed(int failed) const;
    static QColor colorForFailed(int failed);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    FailureMatrix m_matrix;
    std::vector<QCPGraph *> m_graphs; // index: failed count 0..kMaxFailedShown
};

} // namespace loco
