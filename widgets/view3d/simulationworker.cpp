// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulationworker.h"

#include "cpg/cpg.h"
#include "render/offscreenrenderer.h"
#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>

namespace loco {

namespace {

using Seconds = std::chrono::duration<double>;

std::chrono::steady_clock::duration toDuration(double seconds)
{
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(Seconds(seconds));
}

// Behind the wall clock by more than this, playback gives up catching up
// (the robot is too heavy for the chosen speed) and plays as fast as it can
// from where it is; the stats then show the factor actually reached.
constexpr double kMaxLag = 0.25;
// While physics lags, frames are still drawn at least this often.
constexpr double kMinFrameInterval = 0.1;

} // namespace

SimulationWorker::SimulationWorker(QObject *parent) : QObject(parent)
{
    qRegisterMetaType<loco::SimFrame>();
}

SimulationWorker::~SimulationWorker() = default;

std::uint64_t SimulationWorker::setScene(std::optional<SimScene> scene)
{
    const std::lock_guard lock(m_mutex);
    m_scene = std::move(scene);
    ++m_generation;
    m_redraw = true;
    m_wake.notify_all();
    return m_generation;
}

void SimulationWorker::setPlaying(bool playing)
{
    const std::lock_guard lock(m_mutex);
    if (m_playing == playing)
        return;
    m_playing = playing;
    m_stepsLeft = 0;
    m_reanchor = true;
    m_redraw = true; // pausing shows exactly the step it holds
    m_wake.notify_all();
}

void SimulationWorker::stepFrame()
{
    const std::lock_guard lock(m_mutex);
    if (m_playing)
        return;
    const double dt = m_scene ? m_scene->config.dt : 0.01;
    m_stepsLeft = std::max(1, static_cast<int>(std::lround(kStepTime / dt)));
    m_wake.notify_all();
}

void SimulationWorker::restart()
{
    const std::lock_guard lock(m_mutex);
    m_restart = true;
    m_wake.notify_all();
}

void SimulationWorker::setSpeed(double speed)
{
    const std::lock_guard lock(m_mutex);
    m_speed = std::isfinite(speed) ? speed : 1.0;
    m_reanchor = true;
    m_wake.notify_all();
}

void SimulationWorker::setCamera(const Camera &camera, bool follow)
{
    const std::lock_guard lock(m_mutex);
    m_camera = camera;
    m_follow = follow;
    m_redraw = true;
    m_wake.notify_all();
}

void SimulationWorker::setViewport(int width, int height)
{
    const std::lock_guard lock(m_mutex);
    m_width = std::clamp(width, 1, 16384);
    m_height = std::clamp(height, 1, 16384);
    m_redraw = true;
    m_wake.notify_all();
}

void SimulationWorker::setSuspended(bool suspended)
{
    const std::lock_guard lock(m_mutex);
    if (m_suspended == suspended)
        return;
    m_suspended = suspended;
    m_reanchor = true;
    m_redraw = true;
    m_wake.notify_all();
}

void SimulationWorker::frameShown()
{
    const std::lock_guard lock(m_mutex);
    m_framePending = false;
    m_wake.notify_all();
}

void SimulationWorker::stop()
{
    const std::lock_guard lock(m_mutex);
    m_stop = true;
    m_wake.notify_all();
}

bool SimulationWorker::aborted(std::uint64_t generation) const
{
    return m_stop || m_restart || m_generation != generation;
}

void SimulationWorker::run()
{
    std::unique_lock lock(m_mutex);
    std::uint64_t played = 0;   // generation of the last loop started
    bool failed = false;        // the last loop could not play: wait for a change
    m_statsStart = Clock::now();
    while (!m_stop) {
        const bool changed = m_generation != played || m_restart;
        if (m_scene && (!failed || changed)) {
            const SimScene scene = *m_scene;
            played = m_generation;
            m_restart = false;
            if (failed)
                Q_EMIT problem(QString());
            failed = false;
            playScene(scene, played, lock);
            failed = m_lastProblem.has_value();
            if (failed)
                Q_EMIT problem(*m_lastProblem);
            continue;
        }
        // Idle: nothing to play, or a failed loop shown as it stopped; the
        // camera still moves over the last picture.
        const auto now = Clock::now();
        if (failed && !changed && m_redraw && !m_framePending && !m_suspended && m_lastSnapshot
            && m_lastSnapshotScene == played) {
            const WorldSnapshot snapshot = *m_lastSnapshot;
            renderFrame(snapshot, played, lock);
            continue;
        }
        updateStats(now);
        m_wake.wait_until(lock, m_statsStart + toDuration(1.0));
    }
    // The OSMesa context belongs to this thread.
    m_renderer.reset();
}

void SimulationWorker::playScene(const SimScene &scene, std::uint64_t generation,
                                 std::unique_lock<std::mutex> &lock)
{
    m_reanchor = true;
    m_redraw = true;
    m_lastProblem.reset();
    lock.unlock();
    std::optional<QString> failure;
    try {
        const Simulator simulator(scene.organism, scene.config, scene.failures);
        const auto cpg = makeCpg(scene.kind, simulator.model().moduleCount(), scene.parameters);
        if (!cpg) {
            failure = tr("The gait does not fit the robot.");
        } else {
            SimOptions options;
            options.duration = scene.duration;
            options.observeEvery = 1;
            options.observer = [this, generation](const WorldSnapshot &s) { return observe(s, generation); };
            const SimResult result = simulator.run(*cpg, options);
            if (result.unstable)
                failure = tr("The simulation became unstable: %1").arg(QString::fromStdString(result.unstableReason));
        }
    } catch (const std::exception &e) {
        failure = tr("The simulation failed: %1").arg(QString::fromLocal8Bit(e.what()));
    }
    lock.lock();
    m_lastProblem = failure;
}

bool SimulationWorker::observe(const WorldSnapshot &snapshot, std::uint64_t generation)
{
    std::unique_lock lock(m_mutex);
    if (aborted(generation))
        return false;
    // A new loop starts again near t = 0.
    const double advance = snapshot.time - m_simTime;
    m_statsSimAdvance += advance > 0 ? advance : snapshot.time;
    m_simTime = snapshot.time;
    m_redraw = true;
    if (m_stepsLeft > 0) {
        if (--m_stepsLeft > 0)
            return true;
        // The step is done: hold and show where it ended.
    } else if (m_playing && !m_suspended) {
        pace(snapshot, generation, lock);
        return !aborted(generation);
    }
    holdStill(snapshot, generation, lock);
    return !aborted(generation);
}

void SimulationWorker::pace(const WorldSnapshot &snapshot, std::uint64_t generation,
                            std::unique_lock<std::mutex> &lock)
{
    for (;;) {
        const auto now = Clock::now();
        if (m_reanchor) {
            anchorClock(snapshot.time, now);
            m_reanchor = false;
        }
        const bool fast = !(m_speed > 0);
        const double interval = 1.0 / (fast ? kFastFrameRate : kFrameRate);
        auto ideal = now;
        if (!fast) {
            ideal = m_wallAnchor + toDuration((snapshot.time - m_simAnchor) / m_speed);
            if (now > ideal + toDuration(kMaxLag)) {
                anchorClock(snapshot.time, now);
                ideal = now;
            }
        }
        // Lagging physics gets the CPU first; the picture still refreshes.
        const bool lagging = !fast && now > ideal + toDuration(interval);
        if (m_redraw && !m_framePending && now >= m_nextFrame
            && (!lagging || now >= m_lastFrame + toDuration(kMinFrameInterval))) {
            m_nextFrame = std::max(m_nextFrame + toDuration(interval), now);
            renderFrame(snapshot, generation, lock);
            continue;
        }
        updateStats(now);
        if (ideal <= now)
            return;
        auto until = ideal;
        if (m_redraw && !m_framePending)
            until = std::min(until, std::max(m_nextFrame, now));
        m_wake.wait_until(lock, until);
        if (aborted(generation) || !m_playing || m_suspended || m_stepsLeft > 0)
            return;
    }
}

void SimulationWorker::holdStill(const WorldSnapshot &snapshot, std::uint64_t generation,
                                 std::unique_lock<std::mutex> &lock)
{
    for (;;) {
        if (aborted(generation))
            return;
        if (m_stepsLeft > 0 || (m_playing && !m_suspended)) {
            m_reanchor = true;
            return;
        }
        if (m_redraw && !m_framePending && !m_suspended) {
            renderFrame(snapshot, generation, lock);
            continue;
        }
        updateStats(Clock::now());
        m_wake.wait_until(lock, m_statsStart + toDuration(1.0));
    }
}

void SimulationWorker::renderFrame(const WorldSnapshot &snapshot, std::uint64_t generation,
                                   std::unique_lock<std::mutex> &lock)
{
    SimFrame frame;
    frame.camera = m_camera;
    frame.scene = generation;
    const bool follow = m_follow;
    const int width = m_width;
    const int height = m_height;
    m_redraw = false;
    m_framePending = true;
    lock.unlock();

    if (follow)
        frame.camera.follow(snapshot);
    if (!m_renderer || m_renderer->width() != width || m_renderer->height() != height)
        m_renderer = std::make_unique<OffscreenRenderer>(width, height);
    QString error;
    if (m_renderer->render(snapshot, frame.camera)) {
        QImage image(width, height, QImage::Format_RGBA8888);
        const auto &rgba = m_renderer->rgba();
        const auto rowBytes = static_cast<std::size_t>(width) * 4;
        for (int y = 0; y < height; ++y)
            std::memcpy(image.scanLine(y), rgba.data() + rowBytes * static_cast<std::size_t>(y), rowBytes);
        // The raster engine's native format: the GUI thread blits it unconverted.
        image.convertTo(QImage::Format_RGB32);
        frame.image = std::move(image);
    } else {
        error = tr("Cannot draw the robot: %1").arg(QString::fromStdString(m_renderer->lastError()));
    }
    frame.snapshot = snapshot;
    m_lastSnapshot = snapshot;
    m_lastSnapshotScene = generation;
    if (error != m_renderError) {
        m_renderError = error;
        Q_EMIT problem(error);
    }
    Q_EMIT frameReady(frame);

    lock.lock();
    m_lastFrame = Clock::now();
    ++m_statsFrames;
}

void SimulationWorker::anchorClock(double simTime, Clock::time_point now)
{
    m_simAnchor = simTime;
    m_wallAnchor = now;
}

void SimulationWorker::updateStats(Clock::time_point now)
{
    const double elapsed = Seconds(now - m_statsStart).count();
    if (elapsed < 1.0)
        return;
    Q_EMIT statsReady(m_simTime, m_statsSimAdvance / elapsed, m_statsFrames / elapsed);
    m_statsStart = now;
    m_statsSimAdvance = 0;
    m_statsFrames = 0;
}

} // namespace loco
