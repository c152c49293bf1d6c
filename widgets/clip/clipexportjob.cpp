// SPDX-License-Identifier: GPL-3.0-or-later
#include "clipexportjob.h"

#include "cpg/cpg.h"
#include "render/clipencoder.h"
#include "render/offscreenrenderer.h"
#include "sim/simulator.h"

#include <QMetaObject>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace loco {

ClipExportJob::ClipExportJob(Organism organism, Gait gait, FailureScenario failures, SimConfig config,
                             Camera camera, ClipSettings settings, QObject *parent)
    : QObject(parent), m_organism(std::move(organism)), m_gait(std::move(gait)), m_failures(std::move(failures)),
      m_config(config), m_camera(camera), m_settings(std::move(settings))
{
}

ClipExportJob::~ClipExportJob()
{
    cancel();
    wait();
}

int ClipExportJob::stepsPerFrame() const
{
    if (!(m_settings.fps > 0) || !(m_config.dt > 0))
        return 1;
    return std::max(1, static_cast<int>(std::lround(1.0 / (m_settings.fps * m_config.dt))));
}

int ClipExportJob::expectedFrames() const
{
    if (!(m_config.dt > 0) || !(m_settings.seconds > 0))
        return 0;
    // The simulator observes steps 0, k, 2k, ... below the gait's step count.
    const long long steps = std::llround(m_settings.seconds / m_config.dt);
    const long long k = stepsPerFrame();
    return static_cast<int>((steps + k - 1) / k);
}

bool ClipExportJob::start()
{
    if (m_worker.busy()) {
        Q_EMIT failed(tr("The export is already running."));
        return false;
    }
    if (m_gait.parameters.size() != cpgParameterCount(m_gait.kind, m_organism.moduleCount())) {
        Q_EMIT failed(tr("The gait does not fit this robot."));
        return false;
    }
    if (!(m_config.dt > 0 && std::isfinite(m_config.dt))) {
        Q_EMIT failed(tr("The simulation settings are invalid (time step)."));
        return false;
    }
    if (!(m_settings.seconds > 0 && m_settings.seconds <= 600) || !(m_settings.fps > 0 && m_settings.fps <= 240)
        || m_settings.width < 16 || m_settings.height < 16 || m_settings.width > 4096
        || m_settings.height > 4096) {
        Q_EMIT failed(tr("The clip needs 0 < seconds <= 600, 0 < frames per second <= 240 and a size of "
                         "16..4096 pixels each way."));
        return false;
    }
    if (!ClipEncoder::formatFor(m_settings.fileName.toStdString())) {
        Q_EMIT failed(tr("The file name must end in .gif or .mp4."));
        return false;
    }
    if (!ClipEncoder::isAvailable()) {
        Q_EMIT failed(tr("ffmpeg not found: install Debian's ffmpeg to export clips."));
        return false;
    }
    return m_worker.start([this] { run(); });
}

void ClipExportJob::cancel()
{
    m_worker.cancel();
}

void ClipExportJob::wait()
{
    m_worker.wait();
}

void ClipExportJob::run()
{
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    auto fail = [&](const QString &message) {
        post([this, message] {
            m_worker.done();
            Q_EMIT failed(message);
        });
    };
    auto stopped = [&] {
        post([this] {
            m_worker.done();
            Q_EMIT cancelled();
        });
    };
    try {
        // Declared first so it is destroyed last: leaving this function any
        // way but through finish() removes the partial file.
        ClipEncoder encoder;
        const ClipSettings &s = m_settings;
        // The rate the frame spacing really gives, so the clip plays in real time.
        const double clipFps = 1.0 / (stepsPerFrame() * m_config.dt);
        if (auto done = encoder.open(s.fileName.toStdString(), s.width, s.height, clipFps); !done) {
            fail(tr("Cannot export the clip: %1").arg(QString::fromStdString(done.error().toString())));
            return;
        }
        OffscreenRenderer renderer(s.width, s.height);
        if (!renderer.isValid()) {
            fail(tr("Cannot draw the clip: %1").arg(QString::fromStdString(renderer.lastError())));
            return;
        }
        const Simulator simulator(m_organism, m_config, m_failures);
        auto cpg = makeCpg(m_gait.kind, m_organism.moduleCount(), m_gait.parameters);
        if (!cpg)
            throw std::invalid_argument("CPG parameters do not fit the robot");

        const int total = expectedFrames();
        SimOptions options;
        options.duration = s.seconds;
        options.observeEvery = stepsPerFrame();
        Camera camera = m_camera;
        int frames = 0;
        QString problem;
        options.observer = [&](const WorldSnapshot &snapshot) {
            if (m_worker.cancelRequested())
                return false;
            if (s.follow)
                camera.follow(snapshot);
            if (!renderer.render(snapshot, camera)) {
                problem = tr("Cannot draw the clip: %1").arg(QString::fromStdString(renderer.lastError()));
                return false;
            }
            if (auto done = encoder.addFrame(renderer.rgba()); !done) {
                problem = tr("Cannot export the clip: %1").arg(QString::fromStdString(done.error().toString()));
                return false;
            }
            ++frames;
            post([this, frames, total] { Q_EMIT progress(std::min(frames, total), total); });
            return true;
        };
        simulator.run(*cpg, options);
        if (m_worker.cancelRequested()) {
            encoder.abort();
            stopped();
            return;
        }
        if (!problem.isEmpty()) {
            encoder.abort();
            fail(problem);
            return;
        }
        post([this, total] { Q_EMIT progress(total, total); });
        if (auto done = encoder.finish([this] { return m_worker.cancelRequested(); }); !done) {
            if (m_worker.cancelRequested())
                stopped();
            else
                fail(tr("Cannot export the clip: %1").arg(QString::fromStdString(done.error().toString())));
            return;
        }
        post([this, frames] {
            m_worker.done();
            Q_EMIT finished(m_settings.fileName, frames);
        });
    } catch (const std::exception &e) {
        fail(QString::fromLocal8Bit(e.what()));
    }
}

} // namespace loco
