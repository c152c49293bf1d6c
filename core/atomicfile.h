// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QByteArray>
#include <QString>

namespace loco {

// Writes `bytes` to `path` through a temporary file renamed over it
// (QSaveFile): a crash or a full disk leaves the old file or none, never a
// half-written one. On failure the Error names `path`: "cannot write: REASON".
Result<void> writeFileAtomically(const QString &path, const QByteArray &bytes);

} // namespace loco
