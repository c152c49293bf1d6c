// SPDX-License-Identifier: GPL-3.0-or-later
#include "faultinjector.h"

namespace loco {

FaultInjector::FaultInjector(const FaultSettings &settings) : m_settings(settings), m_random(settings.seed) {}

FaultInjector::Action FaultInjector::decide()
{
    if (!active())
        return Action::Pass;
    const double u = std::uniform_real_distribution<double>(0.0, 1.0)(m_random);
    if (u < m_settings.drop) {
        ++m_dropped;
        return Action::Drop;
    }
    if (u < m_settings.drop + m_settings.corrupt) {
        ++m_corrupted;
        return Action::Corrupt;
    }
    if (u < m_settings.drop + m_settings.corrupt + m_settings.delay) {
        ++m_delayed;
        return Action::Delay;
    }
    return Action::Pass;
}

void FaultInjector::damage(std::vector<std::uint8_t> &bytes)
{
    if (bytes.empty())
        return;
    const auto at = std::uniform_int_distribution<std::size_t>(0, bytes.size() - 1)(m_random);
    const int bit = std::uniform_int_distribution<int>(0, 7)(m_random);
    bytes[at] ^= static_cast<std::uint8_t>(1u << bit);
}

} // namespace loco
