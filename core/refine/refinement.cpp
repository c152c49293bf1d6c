// SPDX-License-Identifier: GPL-3.0-or-later
#include "refinement.h"

#include <QByteArray>
#include <QCryptographicHash>

#include <algorithm>

namespace loco {

Refinement::Refinement(const Gait &start, const RefineSettings &settings)
    : m_start(start), m_settings(settings), m_set(settings.parameters, start.kind, start.moduleCount, start.parameters)
{
    m_settings.trials = std::max(1, m_settings.trials);
}

std::optional<std::vector<double>> Refinement::next()
{
    if (m_pending)
        return m_pending;
    if (trialsDone() >= m_settings.trials)
        return std::nullopt;
    if (trialsDone() == 0) {
        m_pending = m_set.expand(m_set.start());
        return m_pending;
    }
    const std::optional<Eigen::VectorXd> point = m_optimizer->next();
    if (!point)
        return std::nullopt;
    m_pending = m_set.expand(*point);
    return m_pending;
}

void Refinement::report(double fitness, const Motion &motion)
{
    if (!m_pending)
        return;
    const bool first = m_fitness.empty();
    m_fitness.push_back(fitness);
    m_dx.push_back(motion.dx);
    // Ties keep the earlier trial: the start stays the answer unless beaten.
    if (m_best < 0 || fitness > m_fitness[std::size_t(m_best)]) {
        m_best = trialsDone() - 1;
        m_bestParameters = *m_pending;
    }
    m_pending.reset();
    if (first) {
        TrialSearchSettings search{m_settings.trials - 1, m_settings.step, m_settings.seed};
        m_optimizer = makeTrialOptimizer(m_settings.method, m_set.bounds(), m_set.start(), fitness, search);
    } else {
        m_optimizer->answer(fitness);
    }
}

Result<void> Refinement::replay(const std::vector<RecordedTrial> &trials, const std::string &recordFile)
{
    for (std::size_t i = 0; i < trials.size(); ++i) {
        const std::optional<std::vector<double>> wanted = next();
        if (!wanted)
            return Error{recordFile, int(i) + 2, 1,
                         "trial " + std::to_string(i) + " is past the end of this refinement ("
                             + std::to_string(m_settings.trials) + " trials)"};
        if (*wanted != trials[i].parameters)
            return Error{recordFile, int(i) + 2, 1,
                         "trial " + std::to_string(i)
                             + " is not the candidate this refinement asks for: the record was made with another "
                               "method, seed, start gait or trial answers"};
        report(trials[i].fitness, trials[i].motion);
    }
    return success();
}

std::optional<double> Refinement::bestFitness() const
{
    if (m_best < 0)
        return std::nullopt;
    return m_fitness[std::size_t(m_best)];
}

RefinementHeader Refinement::header(const std::string &robot, double seconds) const
{
    return RefinementHeader{std::string(refineMethodName(m_settings.method)),
                            m_settings.seed,
                            std::string(parameterSetName(m_settings.parameters)),
                            m_settings.step,
                            m_settings.trials,
                            seconds,
                            robot,
                            gaitHash(m_start)};
}

Gait Refinement::refinedGait(const std::string &robot, double seconds) const
{
    Gait gait = m_start;
    if (m_best >= 0)
        gait.parameters = m_bestParameters;
    // What the simulated fitness was measured under no longer describes it
    // either; the refinement block names the start gait they came with.
    gait.fitness.reset();
    gait.training.reset();
    gait.simRanges.reset();
    gait.drawnPhysics.clear();
    gait.provenance.tool = std::string("loco ") + LOCO_VERSION;
    gait.provenance.method = "refine " + std::string(refineMethodName(m_settings.method));
    gait.provenance.seed = m_settings.seed;
    gait.provenance.settings = "parameters=" + std::string(parameterSetName(m_settings.parameters))
                               + " step=" + std::to_string(m_settings.step)
                               + " trials=" + std::to_string(m_settings.trials);
    gait.provenance.trueEvaluations.reset();
    RefinementSummary s;
    s.method = std::string(refineMethodName(m_settings.method));
    s.seed = m_settings.seed;
    s.parameterSet = std::string(parameterSetName(m_settings.parameters));
    s.step = m_settings.step;
    s.seconds = seconds;
    s.robot = robot;
    s.startGaitHash = gaitHash(m_start);
    s.bestTrial = std::max(0, m_best);
    for (std::size_t i = 0; i < m_fitness.size(); ++i)
        s.trials.push_back({m_fitness[i], m_dx[i]});
    gait.refinement = std::move(s);
    return gait;
}

std::string Refinement::gaitHash(const Gait &gait)
{
    const std::string text = gaitToJson(gait);
    return QCryptographicHash::hash(QByteArrayView(text.data(), qsizetype(text.size())), QCryptographicHash::Sha256)
        .toHex()
        .toStdString();
}

} // namespace loco
