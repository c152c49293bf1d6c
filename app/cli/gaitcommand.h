// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco gait wave ROBOT [--c C] [--amplitude A] [--frequency F] [--out FILE]`:
// the thesis's hand-set travelling wave (2.2.1) as a gait file.
int runGait(const QStringList &arguments);

} // namespace loco::cli
