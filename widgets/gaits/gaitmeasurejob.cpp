// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitmeasurejob.h"

#include "fitness/evaluation.h"
#include "optim/evaluator.h"
#include "optim/failurematrix.h"
#include "optim/rangespread.h"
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
    lowerThisThreadPriority(); // the GUI and the live view come first
    // The evaluator's threads are joined before the last word goes out:
    // the GUI thread then never waits for these low-priority threads.
    const bool complete = measureAll(post);
    post([this, complete] {
        m_worker.done();
        if (complete)
            Q_EMIT finished();
        else
            Q_EMIT cancelled();
    });
}

// Every task in turn; false when cancelled before the end.
template <typename Post>
bool GaitMeasureJob::measureAll(const Post &post)
{
    Evaluator evaluator(m_threads, ThreadPriority::Background);
    for (const Task &task : m_tasks) {
        if (m_worker.cancelRequested())
            return false;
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
                    return false;
                post([this, key = task.key, scenarios = task.scenarios, values = std::move(*fitness)] {
                    Q_EMIT scenariosMeasured(key, scenarios, values);
                });
            }
            if (!task.physics.empty()) {
                if (m_worker.cancelRequested())
                    return false;
                const RangeSpread s = measureRangeSpread(m_organism, task.gait.kind, task.gait.parameters,
                                                         {task.gait.task, task.gait.weights, task.gait.duration},
                                                         task.physics, FailureScenario(), evaluator);
                const RangeSpreadResult spread{task.physics, s.meanDx, s.worstDx, s.meanFitness, s.worstFitness};
                post([this, key = task.key, spread] { Q_EMIT spreadMeasured(key, spread); });
            }
        } catch (const std::exception &e) {
            post([this, key = task.key, message = QString::fromLocal8Bit(e.what())] { Q_EMIT failed(key, message); });
        }
    }
    return true;
}

} // namespace loco
