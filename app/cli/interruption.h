// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco::cli {

// SIGINT and SIGTERM set a flag instead of killing the process, so a long
// command can finish its step and save its state first.
void installInterruptionHandlers();
bool interruptionRequested();

} // namespace loco::cli
