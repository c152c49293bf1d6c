// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulenumbering.h"

namespace loco {

std::map<int, int> moduleRenumbering(const GridCells &before, const GridCells &after, GridCell shift)
{
    std::map<GridCell, int> newNumber;
    int id = 0;
    for (const auto &[cell, orientation] : after)
        newNumber[cell] = ++id;
    std::map<int, int> renumbering;
    id = 0;
    for (const auto &[cell, orientation] : before) {
        ++id;
        const auto it = newNumber.find(GridCell{cell.row + shift.row, cell.col + shift.col});
        if (it != newNumber.end())
            renumbering[id] = it->second;
    }
    return renumbering;
}

FailureScenario renumberFailures(const FailureScenario &failures, const std::map<int, int> &renumbering)
{
    FailureScenario moved;
    for (const auto &[id, failure] : failures.failures())
        if (const auto it = renumbering.find(id); it != renumbering.end())
            moved.set(it->second, failure);
    return moved;
}

std::vector<FailureScenario> renumberScenarios(const std::vector<FailureScenario> &scenarios,
                                               const std::map<int, int> &renumbering)
{
    std::vector<FailureScenario> moved;
    moved.reserve(scenarios.size());
    for (const FailureScenario &scenario : scenarios)
        moved.push_back(renumberFailures(scenario, renumbering));
    return moved;
}

bool renumbers(const std::map<int, int> &renumbering)
{
    for (const auto &[from, to] : renumbering)
        if (from != to)
            return true;
    return false;
}

} // namespace loco
