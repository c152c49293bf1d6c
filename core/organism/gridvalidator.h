// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"
#include "organism.h"

namespace loco {

// Structural checks every organism must pass, wherever it came from (a file
// or the editor): not empty, within the size limits, one connected piece.
// Messages are located at the module they concern, from its source position.
Errors validateOrganism(const Organism &organism, const std::string &fileName);

// The connected parts of an organism, each a sorted list of module ids.
std::vector<std::vector<int>> connectedParts(const Organism &organism);

} // namespace loco
