// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <utility>

namespace loco::cli {

// The gait, and its file's bytes as they go to the robot (which checks
// their SHA-256); prints the problem and returns nullopt on bad input.
// Read once: the bytes parsed are the bytes sent, even from a pipe.
std::optional<std::pair<Gait, QByteArray>> loadGaitAndBytes(const QString &path);

} // namespace loco::cli
