// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco simulate ROBOT --gait G [--seconds S] [--task T] [--fail SCENARIO]
// [--friction MU] [--dt DT] [--trajectory out.csv] [--json]`.
int runSimulate(const QStringList &arguments);

} // namespace loco::cli
