// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/failurescenario.h"
#include "studiodocument.h"

#include <map>
#include <vector>

namespace loco {

// Modules are numbered 1.. in reading order of their cells (row, then
// column), so an edit can renumber modules it did not touch: a new module
// on top becomes #1. These follow each module through an edit.

// Old number → new number of every module whose cell survives the edit.
// The cell `before` calls c is `c + shift` in `after` (an edit at the top or
// left edge moves every cell, see SetCellsCommand).
std::map<int, int> moduleRenumbering(const GridCells &before, const GridCells &after, GridCell shift);

// The failures under the new numbers; failures of removed modules are gone.
FailureScenario renumberFailures(const FailureScenario &failures, const std::map<int, int> &renumbering);

// Each scenario under the new numbers (a scenario of only removed modules
// becomes the healthy one; duplicates stay, the list keeps its order).
std::vector<FailureScenario> renumberScenarios(const std::vector<FailureScenario> &scenarios,
                                               const std::map<int, int> &renumbering);

// True when some surviving module got another number.
bool renumbers(const std::map<int, int> &renumbering);

} // namespace loco
