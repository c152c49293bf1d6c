// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism.h"

#include <string>

namespace loco {

// The .grid text of an organism: a format line, name, description, and the
// canonical grid. Parsing the result gives back the same organism.
std::string writeGrid(const Organism &organism);

} // namespace loco
