// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/failurescenario.h"

#include <QString>

#include <vector>

namespace loco {

// Fitness of some gaits under every scenario of at most K stuck modules
// (thesis Figs. 4.11–4.13): fitness[g][s] for gait g and scenario s.
struct FailureMatrix
{
    std::vector<QString> gaitNames;
    std::vector<FailureScenario> scenarios; // healthy first (stuckCombinations)
    std::vector<std::vector<double>> fitness;
    int maxFailed = 0;
    double seconds = 0;                     // of gait per evaluation

    bool isEmpty() const { return fitness.empty(); }
    static int failedCount(const FailureScenario &s) { return static_cast<int>(s.failures().size()); }
};

} // namespace loco
