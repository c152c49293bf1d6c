// SPDX-License-Identifier: GPL-3.0-or-later
#include "error.h"

namespace loco {

std::string Error::toString() const
{
    if (file.empty() && line <= 0)
        return message; // a problem of no file: an option's value, a peer's answer
    std::string text = file;
    if (line > 0) {
        text += ':' + std::to_string(line);
        text += ':' + std::to_string(column > 0 ? column : 1);
    }
    text += ": ";
    text += message;
    return text;
}

} // namespace loco
