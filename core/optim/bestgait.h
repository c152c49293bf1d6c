// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "optimizationrun.h"

namespace loco {

// The best gait a run has found so far, with its method, seed and every
// setting in its provenance (what `loco optimize --out` writes and what the
// studio adds to its document).
Gait bestGait(const OptimizationRun &run);

} // namespace loco
