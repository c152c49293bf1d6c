// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotrefinement.h"

#include "qtstring.h"

#include <QDateTime>

namespace loco {

RobotRefinement::RobotRefinement(Refinement &refinement, RefinementRecord &record, TrialRunner &runner,
                                 const Gait &start, const TrialSettings &settings, QObject *parent)
    : QObject(parent), m_refinement(refinement), m_record(record), m_runner(runner), m_start(start),
      m_settings(settings)
{
    connect(&m_runner, &TrialRunner::trialFinished, this, &RobotRefinement::onFinished);
    connect(&m_runner, &TrialRunner::trialFailed, this, &RobotRefinement::onFailed);
}

void RobotRefinement::start()
{
    if (m_running)
        return;
    m_running = true;
    m_stopping = false;
    runNext();
}

void RobotRefinement::stop()
{
    if (!m_running)
        return;
    m_stopping = true;
    if (m_runner.isRunning()) {
        m_runner.cancel(); // ends in trialFailed → finished(true)
        return;
    }
    m_running = false;
    Q_EMIT finished(true);
}

void RobotRefinement::runNext()
{
    const std::optional<std::vector<double>> next = m_refinement.next();
    if (!next) {
        m_running = false;
        Q_EMIT finished(false);
        return;
    }
    m_candidate = *next;
    Gait gait = m_start;
    gait.parameters = m_candidate;
    const std::string json = gaitToJson(gait);
    m_runner.run(QByteArray::fromStdString(json), gait, m_settings);
}

void RobotRefinement::onFinished(const TrialRecord &trial)
{
    if (!m_running)
        return;
    const Motion motion = trial.motion.toMotion();
    m_refinement.report(trial.fitness, motion);
    const RecordedTrial recorded{m_candidate, trial.fitness, motion,
                                 QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString()};
    if (Result<void> appended = m_record.append(recorded); !appended) {
        m_running = false;
        Q_EMIT failed(qs(appended.error().toString()));
        return;
    }
    Q_EMIT trialRecorded(m_refinement.trialsDone() - 1, trial.fitness, motion.dx);
    if (m_stopping) {
        m_running = false;
        Q_EMIT finished(true);
        return;
    }
    runNext();
}

void RobotRefinement::onFailed(const QString &message)
{
    if (!m_running)
        return;
    m_running = false;
    if (m_stopping)
        Q_EMIT finished(true);
    else
        Q_EMIT failed(message);
}

} // namespace loco
