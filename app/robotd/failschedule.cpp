// SPDX-License-Identifier: GPL-3.0-or-later
#include "failschedule.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace loco {

Result<TimedFailure> FailSchedule::parseEntry(std::string_view text, int moduleCount)
{
    const auto colon = text.find(':');
    const auto located = [](int column, const std::string &message) {
        return Error{std::string(), 1, column, message};
    };
    if (colon == std::string_view::npos || colon == 0)
        return located(1, "expected SECONDS:FAILURES (e.g. 5:3:stuck=0), got '" + std::string(text) + "'");
    double seconds = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + colon, seconds);
    if (ec != std::errc() || end != text.data() + colon || !std::isfinite(seconds) || seconds < 0)
        return located(1, "expected seconds >= 0 before ':', got '" + std::string(text.substr(0, colon)) + "'");
    auto failures = FailureScenario::parse(text.substr(colon + 1), moduleCount);
    if (!failures)
        return located(int(colon) + 1 + failures.error().column, failures.error().message);
    if (failures->isHealthy())
        return located(int(colon) + 2, "no failures after '" + std::string(text.substr(0, colon + 1)) + "'");
    return TimedFailure{seconds, *failures};
}

void FailSchedule::add(const TimedFailure &entry)
{
    // Stable: entries of the same time strike in the order given.
    const auto at = std::upper_bound(m_entries.begin(), m_entries.end(), entry.atSeconds,
                                     [](double t, const TimedFailure &e) { return t < e.atSeconds; });
    m_entries.insert(at, entry);
}

void FailSchedule::motionStarted(std::uint64_t startUs)
{
    m_startUs = startUs;
    m_next = 0;
    m_running = true;
    m_struck = {};
}

std::vector<const TimedFailure *> FailSchedule::advance(std::uint64_t nowUs)
{
    std::vector<const TimedFailure *> struck;
    if (!m_running)
        return struck;
    while (m_next < m_entries.size() &&
           nowUs >= m_startUs + static_cast<std::uint64_t>(std::llround(m_entries[m_next].atSeconds * 1e6))) {
        m_struck = combine(m_struck, m_entries[m_next].failures);
        struck.push_back(&m_entries[m_next]);
        ++m_next;
    }
    return struck;
}

FailureScenario FailSchedule::combine(const FailureScenario &base, const FailureScenario &over)
{
    FailureScenario out = base;
    for (const auto &[id, failure] : over.failures())
        out.set(id, failure);
    return out;
}

} // namespace loco
