// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "render/camera.h"
#include "simscene.h"

#include <QObject>
#include <QString>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>

namespace loco {

class OffscreenRenderer;

// Plays a SimScene in real time (× speed) and renders it, in its own thread.
//
// run() is the thread's whole life: it builds a Simulator per loop and calls
// Simulator::run() with an observer called every physics step. The observer
// is where playback happens: it paces the run to the wall clock (sleeping on
// a condition variable, so a control change wakes it at once), renders a
// frame when one is due, holds the current step while paused, and returns
// false to abandon the run on a new scene, a restart or stop(). When the
// gait's duration is over, run() starts the next loop. Core stays untouched.
//
// The thread's event loop is busy inside run(), so controls are not queued
// slots: the public setters below are thread-safe (a mutex held only for
// bookkeeping, never while simulating or rendering) and wake the thread.
// Results go out as queued signals.
class SimulationWorker final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SimulationWorker)

public:
    static constexpr double kFrameRate = 60.0;     // frames/s cap while playing
    static constexpr double kFastFrameRate = 30.0; // ... "as fast as possible": CPU goes to physics
    static constexpr double kStepTime = 1.0 / 30;  // s simulated by stepFrame()

    explicit SimulationWorker(QObject *parent = nullptr);
    ~SimulationWorker() override;

    // --- thread-safe controls (called from the GUI thread) ---------------
    // Replaces what is played and restarts; nullopt plays nothing. Returns
    // the generation that the frames of this scene carry.
    std::uint64_t setScene(std::optional<SimScene> scene);
    void setPlaying(bool playing);
    // While paused: advance kStepTime of simulated time, then show it.
    void stepFrame();
    void restart();
    // Simulated seconds per wall second; <= 0 runs as fast as possible.
    void setSpeed(double speed);
    // The user's camera; with follow the target tracks the robot's centroid.
    void setCamera(const Camera &camera, bool follow);
    void setViewport(int width, int height);
    // A hidden view neither simulates nor renders (play state is kept).
    void setSuspended(bool suspended);
    // The GUI took the last frame: until then no new one is rendered, so a
    // busy GUI thread never gets a queue of stale images.
    void frameShown();
    // Ends run() soon (within one physics step or render).
    void stop();

public Q_SLOTS:
    // The worker thread's loop; returns after stop().
    void run();

Q_SIGNALS:
    void frameReady(const loco::SimFrame &frame);
    // About once a second: simulated time of the loop, simulated seconds per
    // wall second and frames rendered per second over the last second.
    void statsReady(double simulatedTime, double realtimeFactor, double framesPerSecond);
    // The loop could not be played (unstable, gait does not fit); it waits
    // for a new scene or a restart. An empty message clears it.
    void problem(const QString &message);

private:
    using Clock = std::chrono::steady_clock;

    void playScene(const SimScene &scene, std::uint64_t generation, std::unique_lock<std::mutex> &lock);
    bool observe(const WorldSnapshot &snapshot, std::uint64_t generation);
    bool aborted(std::uint64_t generation) const;
    void pace(const WorldSnapshot &snapshot, std::uint64_t generation, std::unique_lock<std::mutex> &lock);
    void holdStill(const WorldSnapshot &snapshot, std::uint64_t generation,
                   std::unique_lock<std::mutex> &lock);
    void renderFrame(const WorldSnapshot &snapshot, std::uint64_t generation,
                     std::unique_lock<std::mutex> &lock);
    void anchorClock(double simTime, Clock::time_point now);
    void updateStats(Clock::time_point now);

    // --- shared with the GUI thread, guarded by m_mutex -------------------
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::optional<SimScene> m_scene;
    std::uint64_t m_generation = 0;
    bool m_restart = false;
    bool m_stop = false;
    bool m_playing = true;
    bool m_suspended = false;
    int m_stepsLeft = 0;
    double m_speed = 1.0;
    Camera m_camera;
    bool m_follow = true;
    int m_width = 640;
    int m_height = 480;
    bool m_redraw = true;         // the held picture is out of date
    bool m_framePending = false;
    bool m_reanchor = true;       // speed or play state changed: restart the clock

    // --- worker thread only -----------------------------------------------
    std::unique_ptr<OffscreenRenderer> m_renderer;
    std::optional<QString> m_lastProblem; // why the last loop stopped early
    std::optional<WorldSnapshot> m_lastSnapshot; // the last one drawn ...
    std::uint64_t m_lastSnapshotScene = 0;       // ... and its scene
    QString m_renderError;
    Clock::time_point m_lastFrame;
    double m_simAnchor = 0;       // simulated time at m_wallAnchor
    Clock::time_point m_wallAnchor;
    Clock::time_point m_nextFrame;
    double m_simTime = 0;
    Clock::time_point m_statsStart;
    double m_statsSimAdvance = 0; // simulated s played in this stats window
    int m_statsFrames = 0;
};

} // namespace loco
