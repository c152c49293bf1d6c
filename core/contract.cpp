// SPDX-License-Identifier: GPL-3.0-or-later
#include "contract.h"

#include <cstdio>
#include <cstdlib>

namespace loco {

void contractViolation(std::string_view what, const char *file, unsigned line)
{
    std::fprintf(stderr, "%s:%u: broken precondition: %.*s\n", file, line, static_cast<int>(what.size()), what.data());
    std::fflush(stderr);
    std::abort();
}

} // namespace loco
