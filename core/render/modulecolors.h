// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <array>

namespace loco {

// The colour of module `id` (RGB, 0..1) in every view: grid, 3D and plots,
// so a user recognises module 3 everywhere.
std::array<double, 3> moduleRgb(int id);

} // namespace loco
