// SPDX-License-Identifier: GPL-3.0-or-later
#include "repeatseries.h"

#include "experiment/statistics.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace loco {

RepeatSeries::RepeatSeries(OptimizationRequest base, int count) : m_base(std::move(base)), m_count(std::max(1, count)) {}

OptimizationRequest RepeatSeries::next() const
{
    OptimizationRequest r = m_base;
    r.seed = m_base.seed + static_cast<std::uint64_t>(finishedCount());
    return r;
}

void RepeatSeries::setBudgetAndThreads(const OptimizationRequest &from)
{
    m_base.iterations = from.iterations;
    m_base.evaluations = from.evaluations;
    m_base.minutes = from.minutes;
    m_base.threads = from.threads;
}

void RepeatSeries::record(const std::optional<Gait> &best)
{
    const std::uint64_t seed = next().seed;
    if (!best || !best->fitness) {
        m_count = finishedCount(); // a repeat stopped before its first iteration ends the series
        return;
    }
    m_finals.push_back(*best->fitness);
    if (!m_best || *best->fitness > *m_best->fitness) {
        m_best = best;
        m_bestSeed = seed;
    }
}

std::optional<Gait> RepeatSeries::bestGait() const
{
    if (!m_best)
        return std::nullopt;
    Gait g = *m_best;
    const std::uint64_t last = m_base.seed + static_cast<std::uint64_t>(finishedCount()) - 1;
    char text[200];
    std::snprintf(text, sizeof text, " repeats=%d seeds=%llu..%llu final_median=%.6g final_q1=%.6g final_q3=%.6g",
                  finishedCount(), static_cast<unsigned long long>(m_base.seed), static_cast<unsigned long long>(last),
                  stats::median(m_finals), stats::quantile(m_finals, 0.25), stats::quantile(m_finals, 0.75));
    g.provenance.settings += text;
    return g;
}

QString RepeatSeries::summary() const
{
    if (m_finals.empty())
        return tr("no run finished an iteration");
    return tr("final best over %n run(s): median %1, quartiles %2 – %3; best %4 (seed %5)", nullptr, finishedCount())
        .arg(stats::median(m_finals), 0, 'g', 4)
        .arg(stats::quantile(m_finals, 0.25), 0, 'g', 4)
        .arg(stats::quantile(m_finals, 0.75), 0, 'g', 4)
        .arg(*m_best->fitness, 0, 'g', 5)
        .arg(m_bestSeed);
}

} // namespace loco
