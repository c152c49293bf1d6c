// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <source_location>
#include <string_view>

namespace loco {

// A broken precondition: a bug in the calling code (tell() without ask(), a
// parameter vector of the wrong size), never bad input, which gets a Result
// (docs/architecture.md, "Errors"). Prints what and where on stderr and
// aborts, in every build type: going on would compute garbage.
[[noreturn]] void contractViolation(std::string_view what,
                                    std::source_location where = std::source_location::current());

} // namespace loco
