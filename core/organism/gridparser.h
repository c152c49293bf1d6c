// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "error.h"
#include "organism.h"

#include <string>
#include <string_view>

namespace loco {

struct GridParseResult
{
    Organism organism;
    Errors errors; // every problem found, in file order; empty when valid
    bool ok() const { return errors.empty(); }
};

// Parses the text of a .grid file (docs/robot-format.md) and validates the
// organism it describes. `fileName` is used in messages and, when the file
// has no `name:` header, for the organism's name. Never throws, never hangs:
// any bytes give either an organism or located errors.
GridParseResult parseGrid(std::string_view text, const std::string &fileName);

} // namespace loco
