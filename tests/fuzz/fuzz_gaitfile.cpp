// SPDX-License-Identifier: GPL-3.0-or-later
// Feeds arbitrary bytes to the gait-file reader and the failure-scenario
// parser: either a value or an error, never a crash; what parses must
// write back to text that parses to the same thing.
#include "gait/gait.h"
#include "sim/failurescenario.h"

#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    if (const auto gait = loco::gaitFromJson(text, "fuzz.json")) {
        const std::string again = loco::gaitToJson(*gait);
        const auto reread = loco::gaitFromJson(again, "again.json");
        if (!reread || loco::gaitToJson(*reread) != again || reread->parameters != gait->parameters)
            std::abort();
    } else if (gait.error().message.empty() || gait.error().file != "fuzz.json") {
        std::abort();
    }
    if (const auto scenario = loco::FailureScenario::parse(text.substr(0, 256), 64)) {
        const auto reread = loco::FailureScenario::parse(scenario->toString(), 64);
        if (!reread || !(*reread == *scenario))
            std::abort();
    }
    return 0;
}
