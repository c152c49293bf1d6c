// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco info FILE [--json]`: the module table and CPG parameter counts.
int runInfo(const QStringList &arguments);

} // namespace loco::cli
