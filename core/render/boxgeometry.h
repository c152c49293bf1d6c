// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

namespace loco {

struct BoxSnapshot;

// Geometry shared by the camera's framing and the renderer, so both agree on
// where a box's corners are.

// The box's rotation (row-major, box frame -> world). A hand-built snapshot
// may leave `rotation` at its all-zero default; a degenerate matrix is
// replaced by the identity so the box is still drawn and framed.
std::array<double, 9> boxRotation(const BoxSnapshot &box);

// Corner k (bit 0: +x half-edge, bit 1: +y, bit 2: +z, in the box frame) in
// world coordinates.
std::array<std::array<double, 3>, 8> boxCorners(const BoxSnapshot &box);

} // namespace loco
