// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurematrixjob.h"

#include "cpg/cpg.h"
#include "optim/evaluator.h"
#include "optim/failurematrix.h"
#include "optim/failuretraining.h"

#include <QMetaObject>

#include <algorithm>
#include <exception>

namespace loco {

FailureMatrixJob::FailureMatrixJob(Input input, QObject *parent) : QObject(parent), m_input(std::move(input)) {}

FailureMatrixJob::~FailureMatrixJob()
{
    cancel();
    wait();
    // Events the worker posted to us are dropped by ~QObject.
}

bool FailureMatrixJob::start()
{
    if (m_worker.busy())
        return false;
    const int m = m_input.organism.moduleCount();
    QString problem;
    if (m < 1)
        problem = tr("The robot has no modules.");
    else if (m_input.gaits.empty())
        problem = tr("No gait to evaluate.");
    for (std::size_t g = 0; problem.isEmpty() && g < m_input.gaits.size(); ++g) {
        const Gait &gait = m_input.gaits[g];
        if (gait.parameters.size() != cpgParameterCount(gait.kind, m))
            problem = tr("Gait %1 was made for another robot.").arg(g < m_input.gaitNames.size() ? m_input.gaitNames[g]
                                                                                                   : QString::number(g + 1));
    }
    if (!problem.isEmpty()) {
        Q_EMIT failed(problem);
        return false;
    }

    FailureMatrix matrix;
    matrix.maxFailed = std::clamp(m_input.maxFailed, 0, m);
    matrix.seconds = m_input.seconds;
    matrix.scenarios = stuckCombinations(m, matrix.maxFailed);
    for (std::size_t g = 0; g < m_input.gaits.size(); ++g)
        matrix.gaitNames.push_back(g < m_input.gaitNames.size() ? m_input.gaitNames[g] : QString::number(g + 1));
    return m_worker.start([this, matrix = std::move(matrix)]() mutable { run(std::move(matrix)); });
}

void FailureMatrixJob::cancel()
{
    m_worker.cancel();
}

void FailureMatrixJob::wait()
{
    m_worker.wait();
}

void FailureMatrixJob::run(FailureMatrix matrix)
{
    // Results reach the GUI thread as queued calls on this object, so the
    // public signals are emitted there and m_result is only touched there.
    auto post = [this](auto function) { QMetaObject::invokeMethod(this, std::move(function), Qt::QueuedConnection); };
    const std::size_t scenarioCount = matrix.scenarios.size();
    const int total = static_cast<int>(m_input.gaits.size() * scenarioCount);
    try {
        lowerThisThreadPriority(); // the GUI and the live view come first
        Evaluator evaluator(m_input.threads, ThreadPriority::Background);
        int done = 0;
        for (const Gait &gait : m_input.gaits) {
            const double seconds = m_input.seconds > 0 ? m_input.seconds : gait.duration;
            if (matrix.seconds <= 0)
                matrix.seconds = seconds;
            auto row = fitnessUnderFailures(m_input.organism, gait, seconds, matrix.scenarios, evaluator,
                                            [&](int doneInRow, int) {
                                                post([this, now = done + doneInRow, total] { Q_EMIT progress(now, total); });
                                                return !m_worker.cancelRequested();
                                            });
            if (!row) {
                post([this] {
                    m_worker.done();
                    Q_EMIT cancelled();
                });
                return;
            }
            done += static_cast<int>(scenarioCount);
            matrix.fitness.push_back(std::move(*row));
        }
    } catch (const std::exception &e) {
        post([this, message = QString::fromLocal8Bit(e.what())] {
            m_worker.done();
            Q_EMIT failed(message);
        });
        return;
    }
    post([this, matrix = std::move(matrix)] {
        m_result = matrix;
        m_worker.done();
        Q_EMIT finished();
    });
}

} // namespace loco
