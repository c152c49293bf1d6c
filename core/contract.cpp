// SPDX-License-Identifier: GPL-3.0-or-later
#include "contract.h"

#include <cstdio>
#include <cstdlib>

namespace loco {

void contractViolation(std::string_view what, std::source_location where)
{
    std::fprintf(stderr, "%s:%u: broken precondition: %.*s\n", where.file_name(), static_cast<unsigned>(where.line()),
                 static_cast<int>(what.size()), what.data());
    std::fflush(stderr);
    std::abort();
}

} // namespace loco
