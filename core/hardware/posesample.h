// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco {

// One reading of an overhead tracker (docs/pose-source.md): the organism's
// centre and heading on the floor at robot time t.
struct PoseSample
{
    double t = 0;       // s, robot time
    double x = 0;       // m
    double y = 0;       // m
    double heading = 0; // rad, counter-clockwise positive
};

} // namespace loco
