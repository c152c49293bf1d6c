// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "linkkey.h"
#include "result.h"

#include <QString>

#include <optional>
#include <string>

namespace loco {

// The keys of the robots this user has paired with, by robot id, in one
// owner-only file shared by `loco` and the studio:
// $XDG_CONFIG_HOME/LocoStudio/robot-keys.ini (~/.config/... by default).
class PairingStore
{
public:
    explicit PairingStore(QString path = defaultPath());
    static QString defaultPath();

    const QString &path() const { return m_path; }
    // The key stored for `robotId`; nullopt when there is none, or when the
    // file is missing or cannot be read (readBoundedFile, files::kPairingStore):
    // an unpaired robot then says that it needs a pairing.
    std::optional<LinkKey> key(const std::string &robotId) const;
    // Stores (or replaces) the key; the error names the file.
    Result<void> setKey(const std::string &robotId, const LinkKey &key) const;

private:
    QString m_path;
};

} // namespace loco
