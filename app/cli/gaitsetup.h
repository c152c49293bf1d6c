// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "organism/organism.h"

#include <QString>

#include <optional>

namespace loco::cli {

// A robot and a gait that fits it, both loaded with their errors printed.
struct RobotAndGait
{
    Organism organism;
    Gait gait;
};

std::optional<RobotAndGait> loadRobotAndGait(const QString &robotPath, const QString &gaitPath);

} // namespace loco::cli
