#include "localscheduler.h"

namespace loco {

RunScheduler::Outcome LocalScheduler::run(const std::vector<std::size_t> &pending, const RunExecutor &execute,
                                          const ResultSink &sink, const std::function<bool()> &cancelled,
                                          std::string &error)
{
    for (const std::size_t index : pending) {
        if (cancelled())
            return Outcome::Interrupted;
        auto result = execute(index, cancelled, error);
        if (!result)
            return error.empty() ? Outcome::Interrupted : Outcome::Failed;
        if (auto e = sink(*result)) {
            error = *e;
            return Outcome::Failed;
        }
    }
    return Outcome::Finished;
}

} // namespace loco
