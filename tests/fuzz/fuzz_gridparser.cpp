// SPDX-License-Identifier: GPL-3.0-or-later
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

const std::string kFile = "fuzz.grid";

[[noreturn]] void fail(const char *what, const std::string &detail)
{
    std::fprintf(stderr, "fuzz_gridparser: %s\n%s\n", what, detail.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const loco::GridParseResult first = loco::parseGrid(text, kFile);
    if (!first.ok()) {
        if (first.errors.size() > loco::grid::kMaxErrorsPerFile + 1)
            fail("too many errors", first.errors.back().toString());
        for (const loco::Error &e : first.errors)
            if (e.file != kFile || e.message.empty() || e.line < 0 || e.column < 0)
                fail("malformed error", e.toString());
        return 0;
    }
    if (first.organism.isEmpty())
        fail("empty organism accepted", std::string(text));

    const std::string written = loco::writeGrid(first.organism);
    const loco::GridParseResult second = loco::parseGrid(written, kFile);
    if (!second.ok())
        fail("written grid does not parse", written + "\n" + second.errors.front().toString());
    if (second.organism.canonicalGrid() != first.organism.canonicalGrid())
        fail("canonical grid changed", first.organism.canonicalGrid() + "--\n" + second.organism.canonicalGrid());
    if (second.organism.name() != first.organism.name()
        || second.organism.description() != first.organism.description())
        fail("name or description changed", written);
    if (loco::writeGrid(second.organism) != written)
        fail("writeGrid is not a fixed point", written);
    return 0;
}
