// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizationjob.h"

#include "optim/bestgait.h"
#include "optim/evaluator.h"

#include <QMetaObject>

#include <exception>
#include <limits>

namespace loco {

OptimizationJob::OptimizationJob(const Organism &organism, const OptimizationRequest &settings, QObject *parent)
    : QObject(parent), m_settings(settings)
{
    // Receivers in other threads get these by queued connections.
    qRegisterMetaType<ProgressRecord>();
    qRegisterMetaType<Gait>();
    qRegisterMetaType<State>();
    auto problem = settings.problem(organism);
    if (!problem) {
        m_error = problem.error().text();
        return;
    }
    try {
        m_run = std::make_unique<OptimizationRun>(std::move(*problem), settings.method, settings.seed,
                                                  settings.methodOptions());
        m_settingsText = QString::fromStdString(m_run->settingsText());
        m_objective = RunObjective::of(m_run->problem());
    } catch (const std::exception &e) {
        m_error = tr("Cannot set up the optimization: %1").arg(QString::fromUtf8(e.what()));
    }
}

OptimizationJob::~OptimizationJob()
{
    {
        std::lock_guard lock(m_mutex);
        m_stopRequested = true;
    }
    m_wake.notify_all();
    // Bounded by the iteration in flight; what the worker posts meanwhile is
    // discarded with this object.
    if (m_thread.joinable())
        m_thread.join();
}

void OptimizationJob::setCheckpointPath(const QString &path)
{
    if (m_state == State::Ready)
        m_checkpointPath = path;
}

bool OptimizationJob::restoreCheckpoint(const QString &path, QString *error)
{
    // restoreState refuses a job that cannot take a state; the file is read first.
    const auto saved = loadCheckpointFile(path.toStdString());
    QString why = saved ? QString() : QString::fromStdString(saved.error().message);
    if (saved && restoreState(*saved, &why))
        return true;
    if (error)
        *error = QStringLiteral("%1: %2").arg(path, why);
    return false;
}

bool OptimizationJob::restoreState(const QJsonObject &state, QString *error)
{
    auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    if (!isValid())
        return fail(m_error);
    if (m_state != State::Ready)
        return fail(tr("The optimization has already started."));
    if (auto restored = m_run->restore(state); !restored)
        return fail(QString::fromStdString(restored.error().message));
    m_history = m_run->history();
    if (m_run->iteration() > 0)
        m_best = loco::bestGait(*m_run);
    return true;
}

QJsonObject OptimizationJob::checkpoint()
{
    if (!isValid() || m_state != State::Finished)
        return {};
    // The worker posted "finished" as its last act; joining makes sure it
    // has let go of the run before this thread reads it.
    if (m_thread.joinable())
        m_thread.join();
    return m_run->checkpoint();
}

bool OptimizationJob::start()
{
    if (!isValid() || m_state != State::Ready)
        return false;
    setState(State::Running);
    m_thread = std::thread(&OptimizationJob::work, this);
    return true;
}

void OptimizationJob::pause()
{
    if (m_state != State::Running)
        return;
    {
        std::lock_guard lock(m_mutex);
        m_pauseRequested = true;
        ++m_pauseEpoch;
    }
    setState(State::Pausing);
}

void OptimizationJob::resume()
{
    if (m_state != State::Pausing && m_state != State::Paused)
        return;
    const bool wasPaused = m_state == State::Paused;
    {
        std::lock_guard lock(m_mutex);
        m_pauseRequested = false;
    }
    m_wake.notify_all();
    setState(State::Running);
    if (wasPaused)
        Q_EMIT resumed();
}

void OptimizationJob::stop()
{
    if (m_state != State::Running && m_state != State::Pausing && m_state != State::Paused)
        return;
    {
        std::lock_guard lock(m_mutex);
        m_stopRequested = true;
    }
    m_wake.notify_all();
    setState(State::Stopping);
}

void OptimizationJob::setState(State state)
{
    if (state == m_state)
        return;
    m_state = state;
    Q_EMIT stateChanged(state);
}

bool OptimizationJob::holdOrContinue()
{
    std::unique_lock lock(m_mutex);
    if (m_pauseRequested && !m_stopRequested) {
        const int epoch = m_pauseEpoch;
        QMetaObject::invokeMethod(this, [this, epoch] {
            {
                // A resume (and maybe another pause) may have come first.
                std::lock_guard guard(m_mutex);
                if (epoch != m_pauseEpoch || !m_pauseRequested || m_stopRequested)
                    return;
            }
            setState(State::Paused);
            Q_EMIT paused();
        }, Qt::QueuedConnection);
        m_wake.wait(lock, [this] { return !m_pauseRequested || m_stopRequested; });
    }
    return !m_stopRequested;
}

void OptimizationJob::work()
{
    bool completed = false;
    QString failure;
    std::optional<Gait> finalBest;
    try {
        if (m_priority == ThreadPriority::Background)
            lowerThisThreadPriority(); // this job's own thread evaluates too
        Evaluator evaluator(m_settings.threads, m_priority);
        double previousBest = m_run->iteration() > 0 ? m_run->optimizer().stats().bestFitness
                                                     : -std::numeric_limits<double>::infinity();
        if (holdOrContinue()) {
            completed = m_run->run(evaluator, m_settings.budget(), [&](const ProgressRecord &record) {
                if (!m_checkpointPath.isEmpty()) {
                    if (auto saved = saveCheckpointFile(m_run->checkpoint(), m_checkpointPath.toStdString()); !saved) {
                        failure = QStringLiteral("%1: %2").arg(m_checkpointPath, QString::fromStdString(saved.error().message));
                        return false;
                    }
                }
                std::optional<Gait> improved;
                if (record.bestFitness > previousBest) {
                    previousBest = record.bestFitness;
                    improved = loco::bestGait(*m_run);
                }
                QMetaObject::invokeMethod(this, [this, record, improved] {
                    m_history.push_back(record);
                    Q_EMIT progress(record);
                    if (improved) {
                        m_best = improved;
                        Q_EMIT bestImproved(*improved);
                    }
                }, Qt::QueuedConnection);
                return holdOrContinue();
            });
        }
        if (failure.isEmpty() && m_run->iteration() > 0)
            finalBest = loco::bestGait(*m_run); // with the final counts in its provenance
    } catch (const std::exception &e) {
        failure = tr("The optimization failed: %1").arg(QString::fromUtf8(e.what()));
    }
    QMetaObject::invokeMethod(this, [this, completed, failure, finalBest] {
        if (finalBest)
            m_best = finalBest;
        if (!failure.isEmpty())
            Q_EMIT failed(failure);
        setState(State::Finished);
        Q_EMIT finished(completed && failure.isEmpty());
    }, Qt::QueuedConnection);
}

} // namespace loco
