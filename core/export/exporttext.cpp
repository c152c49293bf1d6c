// SPDX-License-Identifier: GPL-3.0-or-later
#include "exporttext.h"

#include <charconv>
#include <cmath>

namespace loco {

std::string roundTripNumber(double value)
{
    if (!std::isfinite(value))
        return "0.0"; // callers refuse non-finite input first; never emit "inf" into C or XML
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string text(buffer, result.ptr);
    if (text.find_first_of(".eE") == std::string::npos)
        text += ".0";
    return text;
}

std::string commentSafe(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f)
            c = ' ';
        // "*/" would end a C comment and "/*" draws -Wcomment, "??" may start a
        // C99 trigraph, "--" is not allowed inside an XML comment.
        if (!out.empty()) {
            const char last = out.back();
            if ((last == '*' && c == '/') || (last == '/' && c == '*') || (last == '-' && c == '-')
                || (last == '?' && c == '?'))
                out += ' ';
        }
        out += c;
    }
    if (!out.empty() && out.back() == '-')
        out += ' '; // an XML comment may not end in "--->"
    return out;
}

std::string xmlEscape(std::string_view text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string vectorText(const Eigen::Vector3d &v)
{
    // Adding 0.0 turns -0.0 into 0.0: an axis negated at zero stays "0".
    return roundTripNumber(v.x() + 0.0) + ' ' + roundTripNumber(v.y() + 0.0) + ' ' + roundTripNumber(v.z() + 0.0);
}

} // namespace loco
