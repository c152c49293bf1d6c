// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string_view>

namespace loco {

// A broken precondition: a bug in the calling code (tell() without ask(), a
// parameter vector of the wrong size), never bad input, which gets a Result
// (docs/architecture.md, "Errors"). Prints what and where on stderr and
// aborts, in every build type: going on would compute garbage.
// The place comes from __builtin_FILE()/__builtin_LINE(), which GCC and the
// Clang of the fuzz build both have; std::source_location needs Clang 15.
[[noreturn]] void contractViolation(std::string_view what, const char *file = __builtin_FILE(),
                                    unsigned line = __builtin_LINE());

} // namespace loco
