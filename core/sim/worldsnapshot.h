// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>
#include <vector>

namespace loco {

// Module health as drawn by views and recorded in results.
enum class ModuleHealth { Healthy, Stuck, Limp, Weak };

// One box geom of the simulated world, in world coordinates (metres).
struct BoxSnapshot
{
    int moduleId = 0;                  // 1..m
    bool headHalf = false;             // which half of the module
    std::array<double, 3> position{};  // box centre
    std::array<double, 9> rotation{};  // row-major 3x3, box frame -> world
    std::array<double, 3> size{};      // full edge lengths
};

// Everything a view needs to draw one instant of a simulation.
struct WorldSnapshot
{
    double time = 0;
    std::vector<BoxSnapshot> boxes;
    std::vector<ModuleHealth> health; // index moduleId - 1
};

} // namespace loco
