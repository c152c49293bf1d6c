#pragma once

#include "runresult.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// Runs one planned run by index: its result, or nullopt when cancelled
// (error empty) or failed (error set). `cancelled` is polled between iterations.
using RunExecutor = std::function<std::optional<RunResult>(std::size_t index, const std::function<bool()> &cancelled,
                                                           std::string &error)>;
// Takes a finished run (writes it, reports progress); a message stops the study.
using ResultSink = std::function<std::optional<std::string>(const RunResult &result)>;

// How a study's pending runs get run: one after another here (LocalScheduler)
// or spread over MPI ranks (app/cli's MpiScheduler). The sink is called in the
// process that writes the study directory only.
class RunScheduler
{
public:
    enum class Outcome { Finished, Interrupted, Failed };

    virtual ~RunScheduler() = default;
    // `cancelled` says the user asked to stop: no new run starts, runs in flight are abandoned.
    virtual Outcome run(const std::vector<std::size_t> &pending, const RunExecutor &execute, const ResultSink &sink,
                        const std::function<bool()> &cancelled, std::string &error) = 0;
};

} // namespace loco
