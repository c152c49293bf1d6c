// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco failures ROBOT --gait G --max-failed K [--seconds S] [--json]`: the
// gait's fitness under every scenario of up to K modules stuck at 0, sorted,
// healthy first (the data behind thesis Figs. 4.11–4.13).
int runFailures(const QStringList &arguments);

} // namespace loco::cli
