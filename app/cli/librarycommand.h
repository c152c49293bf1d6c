// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco library ROBOT --failures single|pairs [--modes ...] --out LIB.json
// [--resume]`: a gait for every failure scenario, the healthy and the robust
// gait, each scored under every scenario (docs/gait-library.md). The partial
// library is kept beside the output after every finished gait.
int runLibrary(const QStringList &arguments);

} // namespace loco::cli
