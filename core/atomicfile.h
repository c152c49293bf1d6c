#pragma once

#include <QByteArray>
#include <QString>

#include <optional>
#include <string>

namespace loco {

// Writes `bytes` to `path` through a temporary file renamed over it
// (QSaveFile): a crash or a full disk leaves the old file or none, never a
// half-written one. nullopt on success, else "cannot write: REASON".
std::optional<std::string> writeFileAtomically(const QString &path, const QByteArray &bytes);

} // namespace loco
