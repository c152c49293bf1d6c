// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QCPGraph;
class QCustomPlot;

namespace loco {

// The trials of a refinement on the robot: each trial's fitness (dots), the
// best so far (a step line) and the start gait's own trial (a dashed level
// to beat), against the trial number.
class RefinePlot final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RefinePlot)

public:
    explicit RefinePlot(QWidget *parent = nullptr);
    ~RefinePlot() override;

    void clear();
    // Trial `index` (0-based; 0 is the start gait) measured `fitness`.
    void addTrial(int index, double fitness);
    int trialCount() const { return m_count; }
    double bestFitness() const { return m_best; }
    void retranslate();

private:
    QCustomPlot *m_plot;
    QCPGraph *m_trials = nullptr;
    QCPGraph *m_bestLine = nullptr;
    QCPGraph *m_startLine = nullptr;
    int m_count = 0;
    double m_best = 0;
    double m_start = 0;
};

} // namespace loco
