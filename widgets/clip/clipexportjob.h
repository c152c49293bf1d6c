// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "organism/organism.h"
#include "render/camera.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"
#include "jobs/jobthread.h"

#include <QObject>
#include <QString>


namespace loco {

// What a clip export makes: the file (its extension picks GIF or MP4), how
// much of the gait, at what rate and size, and whether the camera follows.
struct ClipSettings
{
    QString fileName;
    double seconds = 5.0;      // of gait, from its start
    double fps = 25.0;         // frames per simulated second
    int width = 640;
    int height = 480;
    bool follow = true;        // the camera's target tracks the robot
};

// Renders a gait into an animated GIF or MP4 in a background thread the job
// owns, with its own Simulator and OffscreenRenderer (never the live view's
// worker), feeding ClipEncoder frame by frame. Cancellable at any frame and
// while ffmpeg encodes; a cancelled or failed export leaves no file (or the
// old one). The destructor cancels and joins. Signals arrive on the job's
// thread.
class ClipExportJob final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ClipExportJob)

public:
    ClipExportJob(Organism organism, Gait gait, FailureScenario failures, SimConfig config, Camera camera,
                  ClipSettings settings, QObject *parent = nullptr);
    ~ClipExportJob() override;

    // Starts once; false (after failed() with the reason) if already started
    // or the settings or gait are unusable.
    bool start();
    // Asks the work to stop at the next frame; returns at once.
    void cancel();
    // Blocks until the worker thread has ended (for tests and destructors).
    void wait();
    // From start() until finished(), cancelled() or failed() is delivered.
    bool isRunning() const { return m_worker.isRunning(); }

    const ClipSettings &settings() const { return m_settings; }
    // Frames the clip gets when the run is not stopped early.
    int expectedFrames() const;
    // Frames the simulation runs between two frames of the clip.
    int stepsPerFrame() const;

Q_SIGNALS:
    // After each frame; done == total while ffmpeg finishes the file.
    void progress(int done, int total);
    void finished(const QString &fileName, int frames);
    void cancelled();
    void failed(const QString &message);

private:
    void run();

    Organism m_organism;
    Gait m_gait;
    FailureScenario m_failures;
    SimConfig m_config;
    Camera m_camera;
    ClipSettings m_settings;
    JobThread m_worker; // last: joined before the members its work uses are destroyed
};

} // namespace loco
