// SPDX-License-Identifier: GPL-3.0-or-later
#include "boxgeometry.h"

#include "sim/worldsnapshot.h"

#include <cmath>

namespace loco {

std::array<double, 9> boxRotation(const BoxSnapshot &box)
{
    const auto &r = box.rotation;
    const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6])
                       + r[2] * (r[3] * r[7] - r[4] * r[6]);
    if (!(std::fabs(det) > 1e-9) || !std::isfinite(det))
        return {1, 0, 0, 0, 1, 0, 0, 0, 1};
    return r;
}

std::array<std::array<double, 3>, 8> boxCorners(const BoxSnapshot &box)
{
    const std::array<double, 9> r = boxRotation(box);
    std::array<std::array<double, 3>, 8> corners{};
    for (int k = 0; k < 8; ++k) {
        const double lx = (k & 1 ? 0.5 : -0.5) * box.size[0];
        const double ly = (k & 2 ? 0.5 : -0.5) * box.size[1];
        const double lz = (k & 4 ? 0.5 : -0.5) * box.size[2];
        for (int i = 0; i < 3; ++i)
            corners[k][i] = box.position[i] + r[3 * i] * lx + r[3 * i + 1] * ly + r[3 * i + 2] * lz;
    }
    return corners;
}

} // namespace loco
