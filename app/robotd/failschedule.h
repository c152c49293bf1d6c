// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/walktrace.h"

#include "result.h"
#include "sim/failurescenario.h"

#include <cstdint>
#include <string_view>
#include <vector>

namespace loco {

// loco-robotd --fail-at: failures that strike the body a number of seconds
// (robot time) into each motion, the physical truth only: the robot's
// session never sees them and has to diagnose them from its angles. A new
// motion starts the schedule again on a mended body.
class FailSchedule final
{
public:
    // "5:3:stuck=0": SECONDS, then the failures in FailureScenario text.
    // Errors name the column within `text`.
    static Result<TimedFailure> parseEntry(std::string_view text, int moduleCount);

    void add(const TimedFailure &entry);
    bool empty() const { return m_entries.empty(); }

    // A motion began at robot time `startUs`.
    void motionStarted(std::uint64_t startUs);
    // Strikes what is due by robot time `nowUs` of the running motion;
    // the entries struck by this call (for the log).
    std::vector<const TimedFailure *> advance(std::uint64_t nowUs);
    // What has struck in this motion, later entries over earlier ones.
    const FailureScenario &struck() const { return m_struck; }

    // `base` with `over`'s modules replacing its own.
    static FailureScenario combine(const FailureScenario &base, const FailureScenario &over);

private:
    std::vector<TimedFailure> m_entries; // in time order
    std::size_t m_next = 0;
    std::uint64_t m_startUs = 0;
    bool m_running = false;
    FailureScenario m_struck;
};

} // namespace loco
