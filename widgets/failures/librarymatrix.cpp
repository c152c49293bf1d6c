// SPDX-License-Identifier: GPL-3.0-or-later
#include "librarymatrix.h"

#include <QCoreApplication>

#include <limits>

namespace loco {

FailureMatrix libraryMatrix(const GaitLibrary &library)
{
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    FailureMatrix matrix;
    matrix.gaitNames = {QCoreApplication::translate("loco::LibraryMatrix", "healthy gait"),
                        QCoreApplication::translate("loco::LibraryMatrix", "robust gait"),
                        QCoreApplication::translate("loco::LibraryMatrix", "library gait")};
    matrix.fitness.assign(3, {});
    for (const GaitLibraryEntry &entry : library.entries) {
        matrix.scenarios.push_back(entry.scenario);
        matrix.maxFailed = std::max(matrix.maxFailed, FailureMatrix::failedCount(entry.scenario));
        matrix.seconds = entry.gait.duration;
        matrix.fitness[0].push_back(entry.healthyFitness.value_or(kNone));
        matrix.fitness[1].push_back(entry.robustFitness.value_or(kNone));
        matrix.fitness[2].push_back(entry.gait.fitness.value_or(kNone));
    }
    if (matrix.scenarios.empty())
        matrix.fitness.clear();
    return matrix;
}

} // namespace loco
