// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurematrix.h"
#include "gait/gaitlibrary.h"

namespace loco {

// Column order of libraryMatrix().
enum class LibraryColumn { Healthy = 0, Robust = 1, Library = 2 };

// A gait library as a failure map: one row per library scenario (healthy
// first, as the library keeps them) and three columns, the healthy gait
// kept, the robust gait and the scenario's own library gait, each scored
// under the row's scenario (GaitLibraryEntry's healthyFitness,
// robustFitness and gait.fitness; NaN where a partial library has none yet).
FailureMatrix libraryMatrix(const GaitLibrary &library);

} // namespace loco
