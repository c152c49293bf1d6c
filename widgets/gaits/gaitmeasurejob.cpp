// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitmeasurejob.h"

#include "fitness/evaluation.h"
#include "optim/evaluator.h"
#include "optim/failurematrix.h"
#include "sim/simulator.h"

#include <QMetaObject>

#include <exception>

namespace loco {

GaitMeasureJob::GaitMeasureJob(Organism organism, std::vector<Task> tasks, int threads, QObject *parent)
    : QObject(parent), m_organism(std::move(organism)), m_tasks(std::move(tasks)), m_threads(threads)
{
}

GaitMeasureJob::~GaitMeasureJob()
{
    cancel();
    wait();
}

bool GaitMeasureJob::start()
{
    return m_worker.start([this] { run(); });
}

void GaitMeasureJob::cancel()
{
    m_worker.cancel();
}

void GaitMeasureJob::wait()
{
    m_worker.wait();
}

void GaitMeasureJob::run()
{
    // Results reach the GUI thread as queued calls on this object.
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    auto stopped = [this, &post] {
        post([this] {
            m_worker.done();
            Q_EMIT cancelled();
        });
    };
    lowerThisThreadPriority(); // the GUI and the live view come first
    Evaluator evaluator(m_threads, ThreadPriority::Background);
    for (const Task &task : m_tasks) {
        if (m_worker.cancelRequested())
            return stopped();
        try {
            if (task.healthy) {
                // Exactly what evaluate() reports for the gait: the table's
                // numbers are core's, not a second scoring.
                const Simulator simulator(m_organism, task.gait.config);
                const Evaluation e = evaluate(simulator, task.gait.kind, task.gait.parameters,
                                              {task.gait.task, task.gait.weights, task.gait.duration});
                const HealthyRun run{e.motion.dx, e.motion.dy, e.motion.dheading, e.fitness, e.sim.unstable};
                post([this, key = task.key, run] { Q_EMIT healthyMeasured(key, run); });
            }
            if (!task.scenarios.empty()) {
                auto fitness = fitnessUnderFailures(m_organism, task.gait, task.gait.duration, task.scenarios, evaluator,
                                                    [this](int, int) { return !m_worker.cancelRequested(); });
                if (!fitness)
                    return stopped();
                post([this, key = task.key, scenarios = task.scenarios, values = std::move(*fitness)] {
                    Q_EMIT scenariosMeasured(key, scenarios, values);
                });
            }
        } catch (const std::exception &e) {
            post([this, key = task.key, message = QString::fromLocal8Bit(e.what())] { Q_EMIT failed(key, message); });
        }
    }
    post([this] {
        m_worker.done();
        Q_EMIT finished();
    });
}

} // namespace loco
