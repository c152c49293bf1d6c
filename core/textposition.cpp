// SPDX-License-Identifier: GPL-3.0-or-later
#include "textposition.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>

namespace loco {

std::pair<int, int> lineColumnAt(std::string_view text, std::size_t offset)
{
    int line = 1, column = 1;
    for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((c & 0xC0) != 0x80) { // not a UTF-8 continuation byte
            ++column;
        }
    }
    return {line, column};
}

std::vector<std::pair<QString, qsizetype>> topLevelJsonKeys(const QByteArray &json)
{
    std::vector<std::pair<QString, qsizetype>> keys;
    int depth = 0;
    bool expectKey = false;
    for (qsizetype i = 0; i < json.size(); ++i) {
        const char c = json[i];
        if (c == '"') {
            const qsizetype start = i;
            QByteArray raw;
            for (++i; i < json.size() && json[i] != '"'; ++i) {
                if (json[i] == '\\' && i + 1 < json.size())
                    raw += json[i++];
                raw += json[i];
            }
            if (depth == 1 && expectKey) {
                // Unescape through the JSON parser itself.
                const QJsonDocument key = QJsonDocument::fromJson("[\"" + raw + "\"]");
                keys.emplace_back(key.array().at(0).toString(), start);
                expectKey = false;
            }
        } else if (c == '{' || c == '[') {
            ++depth;
            expectKey = depth == 1 && c == '{';
        } else if (c == '}' || c == ']') {
            --depth;
        } else if (c == ',' && depth == 1) {
            expectKey = true;
        }
    }
    return keys;
}

} // namespace loco
