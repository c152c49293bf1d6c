// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulecolors.h"

#include <cmath>

namespace loco {

std::array<double, 3> moduleRgb(int id)
{
    // Golden-angle hue steps keep neighbouring ids apart for any module
    // count; saturation 0.43 and value 0.92 as in the grid view.
    const double hue = std::fmod((id - 1) * 137.508, 360.0) / 60.0;
    const double s = 110.0 / 255.0, v = 235.0 / 255.0;
    const double c = v * s;
    const double x = c * (1 - std::fabs(std::fmod(hue, 2.0) - 1));
    const double m = v - c;
    std::array<double, 3> rgb{};
    switch (static_cast<int>(hue)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
    }
    return {rgb[0] + m, rgb[1] + m, rgb[2] + m};
}

} // namespace loco
