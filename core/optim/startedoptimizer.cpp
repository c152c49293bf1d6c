// SPDX-License-Identifier: GPL-3.0-or-later
#include "startedoptimizer.h"

#include "contract.h"
#include "jsonvector.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace loco {

StartedOptimizer::StartedOptimizer(Bounds bounds, std::vector<Eigen::VectorXd> starts, Factory makeInner)
    : m_bounds(std::move(bounds)), m_starts(std::move(starts)), m_makeInner(std::move(makeInner))
{
    if (m_starts.empty())
        contractViolation("StartedOptimizer: no start points");
    for (const Eigen::VectorXd &x : m_starts) {
        if (x.size() != m_bounds.dimension())
            contractViolation("StartedOptimizer: a start point has the wrong size");
    }
    const std::unique_ptr<Optimizer> probe = m_makeInner(m_starts.front(), 0.0);
    m_method = std::string(probe->method());
    m_innerSettings = probe->settingsText();
}

std::vector<Eigen::VectorXd> StartedOptimizer::ask()
{
    return m_inner ? m_inner->ask() : m_starts;
}

void StartedOptimizer::startFrom(std::vector<double> startFitness)
{
    m_startFitness = std::move(startFitness);
    // The first of equally good starts; NaN (never from a finished simulation) ranks last.
    m_chosen = 0;
    for (std::size_t i = 1; i < m_startFitness.size(); ++i) {
        if (m_startFitness[i] > m_startFitness[m_chosen] || std::isnan(m_startFitness[m_chosen]))
            m_chosen = i;
    }
    m_inner = m_makeInner(m_starts[m_chosen], m_startFitness[m_chosen]);
}

void StartedOptimizer::tell(std::span<const double> fitness)
{
    if (m_inner) {
        m_inner->tell(fitness);
        return;
    }
    if (fitness.size() != m_starts.size())
        contractViolation("StartedOptimizer: one fitness value per start point");
    startFrom(std::vector<double>(fitness.begin(), fitness.end()));
}

OptimizerStats StartedOptimizer::stats() const
{
    OptimizerStats s;
    if (!m_inner)
        return s;
    const OptimizerStats inner = m_inner->stats();
    if (inner.iteration > 0) {
        s = inner;
    } else {
        // Right after the starts: their spread is this iteration's population.
        const double n = double(m_startFitness.size());
        s.meanFitness = std::accumulate(m_startFitness.begin(), m_startFitness.end(), 0.0) / n;
        double sq = 0;
        for (double f : m_startFitness)
            sq += (f - s.meanFitness) * (f - s.meanFitness);
        s.stdFitness = std::sqrt(sq / n);
    }
    s.iteration = inner.iteration + 1;
    if (inner.best.size() == 0 || m_startFitness[m_chosen] > inner.bestFitness) {
        s.bestFitness = m_startFitness[m_chosen];
        s.best = m_starts[m_chosen];
    }
    return s;
}

std::string StartedOptimizer::settingsText() const
{
    return m_innerSettings + " starts=structured(" + std::to_string(m_starts.size()) + ")";
}

QJsonObject StartedOptimizer::saveState() const
{
    QJsonObject state{
        {QStringLiteral("method"), QStringLiteral("started")},
        {QStringLiteral("inner_method"), QString::fromStdString(m_method)},
        {QStringLiteral("dimension"), m_bounds.dimension()},
        {QStringLiteral("starts"), static_cast<int>(m_starts.size())},
    };
    if (m_inner) {
        QJsonArray fitness;
        for (double f : m_startFitness)
            fitness.append(f);
        state.insert(QStringLiteral("start_fitness"), fitness);
        state.insert(QStringLiteral("inner"), m_inner->saveState());
    }
    return state;
}

Result<void> StartedOptimizer::restoreState(const QJsonObject &state)
{
    if (state.value(QStringLiteral("method")).toString() != QLatin1String("started")
        || state.value(QStringLiteral("inner_method")).toString().toStdString() != m_method
        || state.value(QStringLiteral("dimension")).toInt() != m_bounds.dimension()
        || state.value(QStringLiteral("starts")).toInt() != static_cast<int>(m_starts.size()))
        return plainError("the state is not of a " + m_method + " search from " + std::to_string(m_starts.size())
                          + " structured starts of this size");
    if (!state.contains(QStringLiteral("inner"))) {
        m_inner.reset();
        m_startFitness.clear();
        return success();
    }
    const QJsonArray fitness = state.value(QStringLiteral("start_fitness")).toArray();
    if (fitness.size() != static_cast<qsizetype>(m_starts.size()))
        return plainError("corrupt state: one fitness value per start is needed");
    std::vector<double> values;
    for (const QJsonValue &v : fitness)
        values.push_back(v.toDouble());
    const std::vector<double> oldFitness = m_startFitness;
    const std::size_t oldChosen = m_chosen;
    std::unique_ptr<Optimizer> oldInner = std::move(m_inner);
    startFrom(values);
    if (auto restored = m_inner->restoreState(state.value(QStringLiteral("inner")).toObject()); !restored) {
        m_startFitness = oldFitness; // unchanged on failure
        m_chosen = oldChosen;
        m_inner = std::move(oldInner);
        return restored;
    }
    return success();
}

} // namespace loco
