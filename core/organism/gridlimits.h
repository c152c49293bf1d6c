// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>

namespace loco::grid {

// Documented in docs/robot-format.md; the limits keep every later stage
// (physics, the 2m²+m parameter CPG, the editor) within sensible sizes.
inline constexpr int kMaxModules = 64;
inline constexpr int kMaxRows = 32;
inline constexpr int kMaxColumns = 32;
inline constexpr std::size_t kMaxFileBytes = 1024 * 1024;
inline constexpr std::size_t kMaxHeaderValueChars = 200;
inline constexpr std::size_t kMaxErrorsPerFile = 50;

} // namespace loco::grid
