// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitsetup.h"

#include "clisupport.h"

#include <cstdio>

namespace loco::cli {

std::optional<RobotAndGait> loadRobotAndGait(const QString &robotPath, const QString &gaitPath)
{
    auto organism = loadOrganism(robotPath);
    if (!organism)
        return std::nullopt;
    auto gait = loadGaitFile(gaitPath.toStdString());
    if (!gait) {
        printError(gait.error());
        return std::nullopt;
    }
    if (auto matches = checkGaitMatches(*gait, *organism, gaitPath.toStdString()); !matches) {
        printError(matches.error());
        return std::nullopt;
    }
    if (auto note = fitnessUnitNote(*gait, gaitPath.toStdString()))
        std::fprintf(stderr, "note: %s\n", note->c_str());
    return RobotAndGait{std::move(*organism), std::move(*gait)};
}

} // namespace loco::cli
