// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurematrix.h"

#include <QString>

namespace loco {

// The failure matrix as CSV, one row per scenario (healthy first) and one
// fitness column per gait: `scenario,failed,<gait>...`. The scenario is in
// the text form `loco failures` and `--fail` read (`2:stuck=0,4:stuck=0`,
// quoted; `none` when healthy); fitness in module lengths (Eq. 4.1).
QString failureMatrixCsv(const FailureMatrix &matrix);

} // namespace loco
