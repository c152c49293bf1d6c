// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <vector>

namespace loco {

// How each module of one robot differs from SimConfig's nominal module: its
// servo's gain, its torque limit and its mass as multiples of the config's
// (docs/robot-profile.md). An empty list means 1 for every module, and a
// scale of 1 leaves every number bit-identical to an unscaled simulation.
struct ModuleScales
{
    std::vector<double> gain;   // × SimConfig::gain (1/s)
    std::vector<double> torque; // × SimConfig::torqueLimit (N·m)
    std::vector<double> mass;   // × SimConfig::moduleMass (kg), both halves

    // The scale of 0-based module `index` in `list`: 1 when the list is empty.
    static double of(const std::vector<double> &list, int index)
    {
        return list.empty() ? 1.0 : list[static_cast<std::size_t>(index)];
    }
    bool operator==(const ModuleScales &) const = default;
};

} // namespace loco
