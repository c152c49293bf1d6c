// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco report DIR`: (re)writes the report of a finished or partial study.
int runReport(const QStringList &arguments);

} // namespace loco::cli
