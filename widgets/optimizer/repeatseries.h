// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "optim/optimizationrequest.h"

#include <QCoreApplication>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace loco {

// Repeats of one setting, run one after another with seeds S, S+1, …:
// what each ended with and which was best. The best run's gait is the
// series' result; its provenance records the series (seeds, median and
// quartiles of the final best fitness), so the spread travels with it.
class RepeatSeries
{
    Q_DECLARE_TR_FUNCTIONS(RepeatSeries)

public:
    RepeatSeries(OptimizationRequest base, int count);

    int count() const { return m_count; }
    int finishedCount() const { return static_cast<int>(m_finals.size()); }
    bool hasNext() const { return finishedCount() < m_count; }
    // The request of the next repeat: the base with the next seed.
    OptimizationRequest next() const;
    const OptimizationRequest &base() const { return m_base; }
    // The remaining repeats run with the budget and threads of `from` (a
    // stopped series continued after the form changed them).
    void setBudgetAndThreads(const OptimizationRequest &from);
    // The repeat that just ended: its best gait (none when stopped before its first iteration).
    void record(const std::optional<Gait> &best);

    // The best repeat's gait, with the series in its provenance.
    std::optional<Gait> bestGait() const;
    // "final best over 5 runs: median 3.12, quartiles 2.95 – 3.40; best 3.61 (seed 4)"
    QString summary() const;

private:
    OptimizationRequest m_base;
    int m_count = 1;
    std::vector<double> m_finals;         // each finished repeat's best fitness
    std::optional<Gait> m_best;
    std::uint64_t m_bestSeed = 0;
};

} // namespace loco
