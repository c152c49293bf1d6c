// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QJsonArray>
#include <QObject>
#include <QTimer>

namespace loco {

class MainWindow;

// `locostudio --measure-performance S`: the studio's own figures measured by
// hand (docs/performance.md) — start-up time to a usable window, then, while
// a PSO run on two threads lasts S seconds with every trail drawn, the view's frame rate, the GUI
// thread's worst event-loop gap and the true evaluations per second. Two
// phases in one run: the evaluators at normal priority (as before), then in
// the background (the studio's setting). Prints one JSON object and quits.
class PerformanceProbe final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PerformanceProbe)

public:
    PerformanceProbe(MainWindow &window, double optimizationSeconds, QObject *parent = nullptr);

    // Call once the window is shown: waits for the event loop to go idle
    // (the usable window), then plays the gait and starts the optimization.
    void start();

private:
    void windowUsable();
    void startPhase();
    void tick();
    void finishPhase();
    void finish();
    void resetCounters();

    MainWindow &m_window;
    double m_optimizationSeconds;
    double m_startupSeconds = 0;
    QTimer m_ticker;       // fires every few ms; its lateness is the GUI latency
    QElapsedTimer m_clock; // since the ticker started
    qint64 m_lastTick = 0;
    qint64 m_worstGapMs = 0;
    qint64 m_worstGapAtMs = 0;
    int m_gapsOver20Ms = 0;
    double m_lastFps = 0;
    double m_maxFps = 0;
    double m_fpsSum = 0;
    int m_fpsSamples = 0;
    long long m_evaluations = 0;
    std::size_t m_phase = 0;
    QJsonArray m_phases; // one result object per finished phase
};

} // namespace loco
