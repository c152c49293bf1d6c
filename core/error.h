// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace loco {

// A located problem: prints as "FILE:LINE:COL: message", "FILE: message"
// without a line, and as the message alone when it concerns no file (an
// option's value, a checkpoint's field, a peer's answer). The error type of
// Result (result.h).
struct Error
{
    std::string file; // the file, option ("--failures") or peer; empty for none
    int line = 0;    // 1-based; 0 when the problem concerns the whole file
    int column = 0;  // 1-based, in characters (code points)
    std::string message;

    std::string toString() const;
    bool operator==(const Error &) const = default;
};

using Errors = std::vector<Error>;

// A problem of no file: a message alone.
inline Error plainError(std::string message)
{
    return Error{{}, 0, 0, std::move(message)};
}

} // namespace loco
