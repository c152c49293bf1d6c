// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialprediction.h"

#include "cpg/cpg.h"
#include "sim/simulator.h"

#include <QMetaObject>

namespace loco {

TrialPrediction::TrialPrediction(Organism organism, Gait gait, double seconds, QObject *parent)
    : QObject(parent), m_organism(std::move(organism)), m_gait(std::move(gait)), m_seconds(seconds)
{
}

TrialPrediction::~TrialPrediction()
{
    m_worker.wait(); // a few seconds of simulation at most; it is not worth a cancel path
}

bool TrialPrediction::start()
{
    if (m_gait.parameters.size() != cpgParameterCount(m_gait.kind, m_organism.moduleCount()))
        return false;
    return m_worker.start([this] {
        const Simulator simulator(m_organism, m_gait.config);
        Evaluation result = evaluate(simulator, m_gait.kind, m_gait.parameters,
                                     EvaluationSettings{m_gait.task, m_gait.weights, m_seconds});
        QMetaObject::invokeMethod(this, [this, result = std::move(result)]() mutable {
            m_result = std::move(result);
            m_done = true;
            m_worker.done();
            Q_EMIT finished();
        }, Qt::QueuedConnection);
    });
}

} // namespace loco
