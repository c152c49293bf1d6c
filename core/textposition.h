// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>

#include <cstddef>
#include <string_view>
#include <utility>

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

} // namespace loco
