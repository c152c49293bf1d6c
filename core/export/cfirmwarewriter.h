// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "gait/gait.h"

#include <string>

namespace loco {

// A gait's CPG as one self-contained C99 file for module firmware
// (docs/export.md): only <math.h>, <stddef.h> and <stdint.h>, no allocation,
// the parameters in round-trip precision, the same arithmetic in the same
// order as core/cpg (so it agrees with it to rounding of the C library's
// sin/cos), and with -DLOCO_GAIT_MAIN a main() that prints the targets over
// a run. `origin` names where the gait came from (its file name) in the
// provenance comment. An error (its file is `origin`) for a gait whose
// parameters do not fit its CPG kind and module count, or are not finite.
Result<std::string> gaitToC(const Gait &gait, const std::string &origin);

} // namespace loco
