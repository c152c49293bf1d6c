// SPDX-License-Identifier: GPL-3.0-or-later
#include "localscheduler.h"

namespace loco {

Result<RunScheduler::Outcome> LocalScheduler::run(const std::vector<std::size_t> &pending, const RunExecutor &execute,
                                                  const ResultSink &sink, const std::function<bool()> &cancelled)
{
    for (const std::size_t index : pending) {
        if (cancelled())
            return Outcome::Interrupted;
        auto result = execute(index, cancelled);
        if (!result)
            return result.error();
        if (!*result)
            return Outcome::Interrupted;
        if (auto taken = sink(**result); !taken)
            return taken.error();
    }
    return Outcome::Finished;
}

} // namespace loco
