// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/messages.h"
#include "sim/trajectory.h"

#include <QTimer>
#include <QWidget>

#include <vector>

class QCPGraph;
class QCPItemStraightLine;
class QCPItemText;
class QComboBox;
class QCustomPlot;
class QLabel;
class QToolButton;

namespace loco {

// The robot's telemetry live against the simulation (thesis Fig. 4.16): per
// module the commanded angle (thin), the robot's actual angle (solid) and
// the simulator's actual angle for the same gait and failures (dashed), in
// module colours, over gait time. The x axis rolls with the newest sample;
// redraws are throttled, so telemetry may come as fast as it likes.
class TelemetryPlot final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TelemetryPlot)

public:
    explicit TelemetryPlot(QWidget *parent = nullptr);
    ~TelemetryPlot() override;

    // Makes graphs for m modules (1-based ids); clears everything.
    void setModuleCount(int modules);
    int moduleCount() const { return static_cast<int>(m_commanded.size()); }
    // One telemetry frame; only frames of a running gait carry a gait time,
    // the others are ignored. A gait time that goes back starts a new run.
    void addTelemetry(const Telemetry &telemetry);
    // The simulation's own run of the same gait (SimOptions::record).
    void setSimulation(const Trajectory &trajectory, const QString &title = {});
    void clearRobot();
    void clearSimulation();
    // A trial's end at `endGaitTime` (s) with its read-out ("robot 0.21 m,
    // simulator 0.33 m: 64 %"): a vertical line and its label, until the
    // robot's data is cleared.
    void markTrial(const QString &text, double endGaitTime);
    QString trialMark() const;
    // The robot switched gaits at `gaitTime` (s): a vertical line and a
    // short label ("library 3:stuck=0"), every switch of the run, until
    // the robot's data is cleared.
    void markSwitch(const QString &text, double gaitTime);
    QStringList switchMarks() const;

    // 0 shows every module, otherwise only module `id`.
    void setVisibleModule(int id);
    int visibleModule() const { return m_visible; }
    // Seconds of gait time in view (rolling window).
    void setWindowSeconds(double seconds);
    double windowSeconds() const { return m_window; }

    // The heading: "Telemetry", or "Telemetry against the simulation of …".
    QString title() const;
    // Telemetry frames plotted since the last clear.
    int robotSampleCount() const { return m_samples; }
    int simulationSampleCount() const { return m_simSamples; }
    QCPGraph *commandedGraph(int moduleId) const;
    QCPGraph *actualGraph(int moduleId) const;
    QCPGraph *simulatedGraph(int moduleId) const;
    QCustomPlot *customPlot() const { return m_plot; }
    QComboBox *moduleSelector() const { return m_selector; }
    // PNG, SVG or PDF by suffix (see exportPlot).
    bool exportTo(const QString &path, int width = 0, int height = 0);

public Q_SLOTS:
    void replotNow();
    void exportDialog();

protected:
    void changeEvent(QEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void retranslate();
    void fitLegendColumns();
    void rebuildSelector();
    void applyVisibility();
    void scheduleReplot();

    QCustomPlot *m_plot = nullptr;
    QLabel *m_title = nullptr;
    QComboBox *m_selector = nullptr;
    QToolButton *m_export = nullptr;
    QToolButton *m_clear = nullptr;
    QCPGraph *m_commandedKey = nullptr;   // legend entries explaining the line styles
    QCPGraph *m_actualKey = nullptr;
    QCPGraph *m_simulatedKey = nullptr;
    std::vector<QCPGraph *> m_commanded, m_actual, m_simulated;
    QTimer m_replotTimer;
    QCPItemStraightLine *m_trialLine = nullptr;
    QCPItemText *m_trialText = nullptr;
    std::vector<std::pair<QCPItemStraightLine *, QCPItemText *>> m_switches;
    QString m_simTitle;
    int m_visible = 0;
    double m_window = 10.0;
    double m_lastTime = -1;
    int m_samples = 0;
    int m_simSamples = 0;
};

} // namespace loco
