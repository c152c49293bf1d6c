// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QStringList>

namespace loco::cli {

// `loco validate FILE...`: reports every problem in every file.
int runValidate(const QStringList &arguments);

} // namespace loco::cli
