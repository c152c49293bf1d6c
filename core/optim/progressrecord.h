// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QJsonObject>

#include <string>

namespace loco {

// One line of an optimization's history: what the live plot, the progress
// bar, --progress JSON lines and the history CSV show.
struct ProgressRecord
{
    int iteration = 0;
    long long trueEvaluations = 0;      // simulations run so far (one per candidate and scenario)
    long long estimatedEvaluations = 0; // fitness values estimated instead, so far
    double bestFitness = 0;
    double meanFitness = 0;
    double stdFitness = 0;
    double elapsedSeconds = 0;
    double remainingSeconds = 0;        // estimate; 0 when unknown

    QJsonObject toJson() const;
    static ProgressRecord fromJson(const QJsonObject &object);
    static std::string csvHeader();
    std::string csvRow() const;
};

} // namespace loco
