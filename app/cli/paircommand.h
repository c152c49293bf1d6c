// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// loco pair URL [--code CODE]: checks the robot's pairing code with a signed
// auth-check and stores the key for the robot's id (PairingStore), so every
// later verb and the studio sign their frames to it.
int runPair(const QStringList &arguments);

} // namespace loco::cli
