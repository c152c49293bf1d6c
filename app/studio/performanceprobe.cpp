// SPDX-License-Identifier: GPL-3.0-or-later
#include "performanceprobe.h"

#include "mainwindow.h"
#include "studioapplication.h"
#include "optimizer/optimizationjob.h"
#include "optim/threadpriority.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "document/studiodocument.h"
#include "view3d/simview.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QUndoStack>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <memory>
#include <cstdio>

namespace loco {

namespace {

// Before and after, in one run: the evaluators as the command line runs
// them, then as the studio does.
struct Phase
{
    const char *name;
    ThreadPriority priority;
};
constexpr Phase kPhases[] = {{"normal", ThreadPriority::Normal}, {"background", ThreadPriority::Background}};

// Seconds since this process was created (exec and dynamic linking count:
// that is what a user waits for). Linux /proc; 10 ms resolution.
double processAgeSeconds()
{
    QFile stat(QStringLiteral("/proc/self/stat"));
    QFile uptime(QStringLiteral("/proc/uptime"));
    if (!stat.open(QIODevice::ReadOnly) || !uptime.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray statText = stat.readAll();
    // Field 22 (starttime) counts from the closing parenthesis of the name.
    const QList<QByteArray> fields = statText.mid(statText.lastIndexOf(')') + 2).split(' ');
    if (fields.size() < 20)
        return -1;
    const double started = fields.at(19).toDouble() / double(sysconf(_SC_CLK_TCK));
    const double now = uptime.readAll().split(' ').value(0).toDouble();
    return now - started;
}

double peakMegabytes()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

} // namespace

PerformanceProbe::PerformanceProbe(MainWindow &window, double optimizationSeconds, QObject *parent)
    : QObject(parent), m_window(window), m_optimizationSeconds(optimizationSeconds)
{
    m_ticker.setInterval(5);
    m_ticker.setTimerType(Qt::PreciseTimer);
    connect(&m_ticker, &QTimer::timeout, this, &PerformanceProbe::tick);
    connect(m_window.simView(), &SimView::statsChanged, this, [this](double, double fps) { m_lastFps = fps; });
}

void PerformanceProbe::start()
{
    m_window.simView()->setFixedSize(800, 600); // the size the targets are stated for
    // Usable: the view has shown its first picture and the event loop has
    // handled everything queued until then (layout, the window's first paint).
    auto first = std::make_shared<QMetaObject::Connection>();
    *first = connect(m_window.simView(), &SimView::frameChanged, this, [this, first] {
        disconnect(*first);
        QTimer::singleShot(0, this, &PerformanceProbe::windowUsable);
    });
}

void PerformanceProbe::windowUsable()
{
    m_startupSeconds = processAgeSeconds();
    // Measured with every trail drawn: the centre's and each module's.
    if (const auto &organism = m_window.document()->organism())
        for (int module = 1; module <= organism->moduleCount(); ++module)
            m_window.simView()->setModuleTrail(module, true);
    m_window.simView()->setPlaying(true);
    // Frame-rate samples once a second, after each phase has warmed up.
    auto *sampler = new QTimer(this);
    sampler->setInterval(1000);
    connect(sampler, &QTimer::timeout, this, [this] {
        if (!m_ticker.isActive() || m_clock.elapsed() < 2000 || m_lastFps <= 0)
            return;
        m_fpsSum += m_lastFps;
        m_maxFps = std::max(m_maxFps, m_lastFps);
        ++m_fpsSamples;
    });
    sampler->start();
    if (auto *app = qobject_cast<StudioApplication *>(QCoreApplication::instance()))
        app->startTimingEvents();
    startPhase();
}

void PerformanceProbe::resetCounters()
{
    m_lastTick = 0;
    m_worstGapMs = 0;
    m_worstGapAtMs = 0;
    m_gapsOver20Ms = 0;
    m_lastFps = 0;
    m_maxFps = 0;
    m_fpsSum = 0;
    m_fpsSamples = 0;
    m_evaluations = 0;
}

void PerformanceProbe::startPhase()
{
    OptimizerPanel *panel = m_window.optimizerPanel();
    OptimizationRequest settings = panel->settings();
    settings.method = "pso";
    settings.kind = CpgKind::Sine;
    settings.iterations = 100000; // stopped by the clock, not the budget
    settings.threads = 2;
    settings.seed = 1;
    panel->setSettings(settings);
    panel->setThreadPriority(kPhases[m_phase].priority);
    if (!panel->start()) {
        std::fprintf(stderr, "locostudio: the optimization did not start\n");
        QCoreApplication::exit(1);
        return;
    }
    resetCounters();
    m_clock.start();
    m_ticker.start();
    QTimer::singleShot(int(m_optimizationSeconds * 1000), this, &PerformanceProbe::finishPhase);
}

void PerformanceProbe::tick()
{
    const qint64 now = m_clock.elapsed();
    const qint64 gap = now - m_lastTick - m_ticker.interval();
    if (gap > m_worstGapMs) {
        m_worstGapMs = gap;
        m_worstGapAtMs = now;
    }
    if (gap > 20)
        ++m_gapsOver20Ms;
    m_lastTick = now;
}

void PerformanceProbe::finishPhase()
{
    m_ticker.stop();
    OptimizerPanel *panel = m_window.optimizerPanel();
    if (const OptimizationJob *job = panel->job(); job && !job->history().empty())
        m_evaluations = job->history().back().trueEvaluations;
    const double seconds = double(m_clock.elapsed()) / 1000.0;
    QJsonObject phase;
    phase[QStringLiteral("evaluator_priority")] = QLatin1String(kPhases[m_phase].name);
    phase[QStringLiteral("view_fps_mean")] = m_fpsSamples > 0 ? m_fpsSum / m_fpsSamples : 0.0;
    phase[QStringLiteral("view_fps_max")] = m_maxFps;
    phase[QStringLiteral("optimization_seconds")] = seconds;
    phase[QStringLiteral("true_evaluations")] = double(m_evaluations);
    phase[QStringLiteral("evaluations_per_second")] = seconds > 0 ? double(m_evaluations) / seconds : 0.0;
    phase[QStringLiteral("worst_gui_gap_ms")] = double(m_worstGapMs);
    phase[QStringLiteral("worst_gui_gap_at_seconds")] = double(m_worstGapAtMs) / 1000.0;
    phase[QStringLiteral("gui_gaps_over_20_ms")] = m_gapsOver20Ms;
    m_phases.append(phase);
    panel->stop();
    // The next phase starts once this run has wound down.
    auto *wait = new QTimer(this);
    wait->setInterval(50);
    connect(wait, &QTimer::timeout, this, [this, wait, panel] {
        if (panel->isRunning())
            return;
        wait->deleteLater();
        if (++m_phase < std::size(kPhases))
            startPhase();
        else
            finish();
    });
    wait->start();
}

void PerformanceProbe::finish()
{
    QJsonObject result;
    result[QStringLiteral("startup_seconds")] = m_startupSeconds;
    result[QStringLiteral("view_width")] = m_window.simView()->width();
    result[QStringLiteral("view_height")] = m_window.simView()->height();
    result[QStringLiteral("module_trails")] = static_cast<int>(m_window.simView()->measurement().trackedModules().size());
    result[QStringLiteral("optimization_threads")] = 2;
    result[QStringLiteral("phases")] = m_phases;
    result[QStringLiteral("peak_memory_mb")] = peakMegabytes();
    if (const auto *app = qobject_cast<StudioApplication *>(QCoreApplication::instance())) {
        QJsonArray slowest;
        for (const StudioApplication::SlowEvent &e : app->slowestEvents())
            slowest.append(QJsonObject{{QStringLiteral("ms"), e.milliseconds},
                                       {QStringLiteral("at_seconds"), e.atSeconds},
                                       {QStringLiteral("receiver"), e.receiver},
                                       {QStringLiteral("event_type"), e.eventType}});
        result[QStringLiteral("slowest_events")] = slowest;
    }
    std::printf("%s\n", QJsonDocument(result).toJson(QJsonDocument::Indented).constData());
    std::fflush(stdout);
    m_window.document()->undoStack()->setClean(); // quit without the save question
    QCoreApplication::quit();
}

} // namespace loco
