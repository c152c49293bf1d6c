// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco::cli {

// The CLI's contract: 0 success, 1 runtime failure, 2 bad input or usage.
enum ExitCode : int { Success = 0, RuntimeFailure = 1, BadInput = 2 };

} // namespace loco::cli
