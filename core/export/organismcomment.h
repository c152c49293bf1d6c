// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/organism.h"
#include "sim/simconfig.h"

#include <string>
#include <string_view>

namespace loco {

// The opening lines of an export's XML comment (docs/export.md): what the
// file is, the tool version, the organism's content hash and canonical grid,
// and the model constants, so a file says what made it.
std::string organismComment(const Organism &organism, std::string_view format, const SimConfig &config);

} // namespace loco
