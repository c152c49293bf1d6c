#pragma once

#include "sim/failurescenario.h"
#include "document/studiodocument.h"

#include <map>

namespace loco {

// Modules are numbered 1.. in reading order of their cells (row, then
// column), so an edit can renumber modules it did not touch: a new module
// on top becomes #1. These follow each module through an edit.

// Old number → new number of every module whose cell survives the edit.
// `after` is in the edit's coordinates, which `shift` was added to (see
// moveToOrigin): the cell `before` calls c is `c + shift` in `after`.
std::map<int, int> moduleRenumbering(const GridCells &before, const GridCells &after, GridCell shift);

// The failures under the new numbers; failures of removed modules are gone.
FailureScenario renumberFailures(const FailureScenario &failures, const std::map<int, int> &renumbering);

// True when some surviving module got another number.
bool renumbers(const std::map<int, int> &renumbering);

} // namespace loco
