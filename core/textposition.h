// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace loco {

// Line and column (1-based, the column in code points) of a byte offset in
// UTF-8 text: where a JSON parser's error offset or a key's position is
// for a FILE:LINE:COL message. An offset past the end counts to the end.
std::pair<int, int> lineColumnAt(std::string_view text, std::size_t offset);

inline std::pair<int, int> lineColumnAt(const QByteArray &text, qsizetype offset)
{
    return lineColumnAt(std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
                        static_cast<std::size_t>(std::max<qsizetype>(0, offset)));
}

// The byte offset of every key of the top-level object of valid JSON, in
// file order (a key written twice appears twice): QJsonDocument keeps no
// positions, and a file format's "unknown key" error needs the key's place.
std::vector<std::pair<QString, qsizetype>> topLevelJsonKeys(const QByteArray &json);

} // namespace loco
