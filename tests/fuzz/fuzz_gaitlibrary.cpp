// SPDX-License-Identifier: GPL-3.0-or-later
// Feeds arbitrary bytes to the gait-library reader: either a library or an
// error naming the file, never a crash; what parses must write back to
// text that parses to the same text again.
#include "gait/gaitlibrary.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    if (const auto library = loco::gaitLibraryFromJson(text, "fuzz.json")) {
        const std::string again = loco::gaitLibraryToJson(*library);
        const auto reread = loco::gaitLibraryFromJson(again, "again.json");
        if (!reread || loco::gaitLibraryToJson(*reread) != again || reread->entries.size() != library->entries.size())
            std::abort();
    } else if (library.error().message.empty() || library.error().file != "fuzz.json" || library.error().line < 0
               || library.error().column < 0) {
        std::abort();
    }
    return 0;
}
