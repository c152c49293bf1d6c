// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCommandLineParser>
#include <QString>

#include <optional>

namespace loco::cli {

// The pose source of a verb on a robot (trial, refine): --pose-from, else
// the robot's tracker beside its --to link (docs/pose-source.md: the link
// port + 1). Prints a usage error and returns nullopt for a bad URL or a
// serial link without --pose-from.
std::optional<QString> poseSourceUrl(const QCommandLineParser &parser, const QString &verb);

} // namespace loco::cli
