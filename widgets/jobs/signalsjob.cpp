// SPDX-License-Identifier: GPL-3.0-or-later
#include "signalsjob.h"

#include "cpg/cpg.h"
#include "sim/simulator.h"

#include <QMetaObject>

#include <cmath>
#include <exception>

namespace loco {

SignalsJob::SignalsJob(Organism organism, Gait gait, FailureScenario failures, double seconds, QObject *parent)
    : QObject(parent), m_organism(std::move(organism)), m_gait(std::move(gait)), m_failures(std::move(failures)),
      m_seconds(seconds)
{
}

SignalsJob::~SignalsJob()
{
    cancel();
    wait();
}

bool SignalsJob::start()
{
    if (m_worker.busy())
        return false;
    if (m_gait.parameters.size() != cpgParameterCount(m_gait.kind, m_organism.moduleCount()) || !(m_seconds > 0)) {
        Q_EMIT failed(tr("The gait does not fit this robot."));
        return false;
    }
    return m_worker.start([this] { run(); });
}

void SignalsJob::cancel()
{
    m_worker.cancel();
}

void SignalsJob::wait()
{
    m_worker.wait();
}

void SignalsJob::run()
{
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    try {
        const Simulator simulator(m_organism, m_gait.config, m_failures);
        auto cpg = makeCpg(m_gait.kind, m_organism.moduleCount(), m_gait.parameters);
        if (!cpg)
            throw std::invalid_argument("CPG parameters do not fit the robot");
        SimOptions options;
        options.duration = m_seconds;
        options.record = true;
        // A sample every physics step: the spectrum's rate is 1/dt.
        options.recordEvery = 1;
        const double dt = m_gait.config.dt;
        // Every ~0.5 s of simulated time: cheap, and cancelling is prompt.
        options.observeEvery = std::max(1, static_cast<int>(std::lround(0.5 / dt)));
        int lastPercent = -1;
        options.observer = [&](const WorldSnapshot &snapshot) {
            const int percent = static_cast<int>(100 * snapshot.time / m_seconds);
            if (percent != lastPercent) {
                lastPercent = percent;
                post([this, percent] { Q_EMIT progress(percent / 100.0); });
            }
            return !m_worker.cancelRequested();
        };
        SimResult result = simulator.run(*cpg, options);
        if (m_worker.cancelRequested()) {
            post([this] {
                m_worker.done();
                Q_EMIT cancelled();
            });
            return;
        }
        // An unstable run still shows what happened up to the guard's stop.
        post([this, trajectory = std::move(result.trajectory),
              problem = result.unstable ? QString::fromStdString(result.unstableReason) : QString()] {
            m_trajectory = trajectory;
            m_problem = problem;
            m_worker.done();
            Q_EMIT finished();
        });
    } catch (const std::exception &e) {
        post([this, message = QString::fromLocal8Bit(e.what())] {
            m_worker.done();
            Q_EMIT failed(message);
        });
    }
}

} // namespace loco
