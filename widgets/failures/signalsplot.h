// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/failurescenario.h"

#include "sim/simconfig.h"
#include "sim/trajectory.h"

#include <QWidget>

#include <limits>
#include <memory>

class QCPGraph;
class QCPItemRect;
class QCPItemStraightLine;
class QCPItemText;
class QCustomPlot;
class QDoubleSpinBox;
class QLabel;
class QSplitter;
class QPushButton;

namespace loco {

class SignalsJob;
class StudioDocument;

// Each module's target and actual hinge angle over time (thesis Fig. 2.3:
// targets solid, actual angles lighter and dashed, in module colours), and
// the amplitude spectrum of each target with a line at the highest
// frequency the hinge can follow: a target A·sin(2πft) needs a peak speed
// of 2πfA, so above f = maxJointSpeed / (2π·A) the hinge lags behind. A is
// the largest target amplitude (half the peak-to-peak) over the modules, so
// the line is where the most demanding module starts to fall behind.
class SignalsPlot final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SignalsPlot)

public:
    // With a document, a toolbar simulates its current gait (simulate()).
    explicit SignalsPlot(StudioDocument *document = nullptr, QWidget *parent = nullptr);
    ~SignalsPlot() override;

    // Shows a recorded trajectory (SimOptions::record); `config` gives the
    // hinge's speed limit. `title` names what was simulated.
    // `failures`: what was wrong while it was recorded; failed modules are
    // drawn grey and dotted and named with their state.
    void setTrajectory(const Trajectory &trajectory, const SimConfig &config, const QString &title = {},
                       const FailureScenario &failures = {});
    void clear();

    int moduleCount() const { return m_modules; }
    QCustomPlot *timePlot() const { return m_timePlot; }
    QCustomPlot *spectrumPlot() const { return m_spectrumPlot; }
    // Graphs of module `moduleId` (1-based); nullptr if there is none.
    QCPGraph *targetGraph(int moduleId) const;
    QCPGraph *actualGraph(int moduleId) const;
    QCPGraph *spectrumGraph(int moduleId) const;
    // Hz; infinity when every target is flat.
    double followableFrequency() const { return m_followable; }

    // Simulates the document's current gait (the travelling wave when none
    // fits) under the document's failures for `seconds` in the background
    // and shows the result; false if the organism is not valid.
    bool simulate(const StudioDocument &document, double seconds);
    void cancelSimulation();
    bool isSimulating() const;

    // Room for the plots side by side, whatever their orientation now.
    QSize minimumSizeHint() const override;

Q_SIGNALS:
    void simulationFinished();
    void simulationFailed(const QString &message);

protected:
    void changeEvent(QEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void retranslate();
    void exportPlots();
    void fitLegendColumns();

    StudioDocument *m_document;
    QLabel *m_title = nullptr;
    QLabel *m_secondsLabel = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QPushButton *m_simulate = nullptr;
    QPushButton *m_export = nullptr;
    QCustomPlot *m_timePlot = nullptr;
    QCustomPlot *m_spectrumPlot = nullptr;
    QSplitter *m_splitter = nullptr; // the two plots, stacked or side by side
    bool m_splitShared = false;      // the plots' first share of the room is given
    QCPGraph *m_targetKey = nullptr;    // legend entries explaining the line styles
    QCPGraph *m_actualKey = nullptr;
    QCPItemStraightLine *m_limitLine = nullptr;
    QCPItemRect *m_limitShade = nullptr;
    QCPItemText *m_limitLabel = nullptr;
    std::vector<QCPGraph *> m_targets, m_actuals, m_spectra;
    int m_modules = 0;
    double m_followable = std::numeric_limits<double>::infinity();
    double m_amplitude = 0;
    QString m_subject;
    QString m_problem;   // why the last simulation stopped early
    std::unique_ptr<SignalsJob> m_job;
};

} // namespace loco
