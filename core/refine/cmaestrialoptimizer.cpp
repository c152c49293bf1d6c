// SPDX-License-Identifier: GPL-3.0-or-later
#include "cmaestrialoptimizer.h"

namespace loco {

namespace {

CmaesSettings cmaesSettings(const Eigen::VectorXd &start, double startFitness, const TrialSearchSettings &settings)
{
    CmaesSettings s;
    s.sigma0 = settings.step;
    s.start = start;
    s.startFitness = startFitness;
    return s;
}

} // namespace

CmaesTrialOptimizer::CmaesTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                                         const TrialSearchSettings &settings)
    : m_cmaes(bounds, cmaesSettings(start, startFitness, settings), settings.seed), m_budget(settings.candidates)
{
}

std::optional<Eigen::VectorXd> CmaesTrialOptimizer::next()
{
    if (m_fitness.size() < m_generation.size())
        return m_generation[m_fitness.size()];
    if (m_asked >= m_budget)
        return std::nullopt;
    m_generation = m_cmaes.ask();
    m_fitness.clear();
    return m_generation.front();
}

void CmaesTrialOptimizer::answer(double fitness)
{
    if (m_fitness.size() >= m_generation.size())
        return;
    m_fitness.push_back(fitness);
    ++m_asked;
    // A generation the budget cuts short is never told: its partial ranking
    // would move the mean on too few samples, and the best so far is kept
    // by the caller anyway.
    if (m_fitness.size() == m_generation.size())
        m_cmaes.tell(m_fitness);
    else if (m_asked >= m_budget)
        m_generation.resize(m_fitness.size());
}

} // namespace loco
