// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "runresult.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace loco {

// Runs one planned run by index: its result, nullopt when cancelled, or why
// it failed. `cancelled` is polled between iterations.
using RunExecutor =
    std::function<Result<std::optional<RunResult>>(std::size_t index, const std::function<bool()> &cancelled)>;
// Takes a finished run (writes it, reports progress); an error stops the study.
using ResultSink = std::function<Result<void>(const RunResult &result)>;

// How a study's pending runs get run: one after another here (LocalScheduler)
// or spread over MPI ranks (app/cli's MpiScheduler). The sink is called in the
// process that writes the study directory only.
class RunScheduler
{
public:
    enum class Outcome { Finished, Interrupted };

    virtual ~RunScheduler() = default;
    // `cancelled` says the user asked to stop: no new run starts, runs in
    // flight are abandoned. A failed run or sink ends it with that error.
    virtual Result<Outcome> run(const std::vector<std::size_t> &pending, const RunExecutor &execute,
                                const ResultSink &sink, const std::function<bool()> &cancelled) = 0;
};

} // namespace loco
