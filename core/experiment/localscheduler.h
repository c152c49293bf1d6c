// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "runscheduler.h"

namespace loco {

// Runs the pending runs one after another in this process; each run uses the
// whole evaluator thread pool the executor was given.
class LocalScheduler final : public RunScheduler
{
public:
    Result<Outcome> run(const std::vector<std::size_t> &pending, const RunExecutor &execute, const ResultSink &sink,
                        const std::function<bool()> &cancelled) override;
};

} // namespace loco
