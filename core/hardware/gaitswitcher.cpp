// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitswitcher.h"

#include "cpg/parameterlayout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace loco {

namespace {

// How far a diagnosis is from an entry's scenario; nullopt when they are
// different scenarios (other modules or modes, or a value out of tolerance).
std::optional<double> distance(const FailureScenario &diagnosed, const FailureScenario &entry)
{
    const auto &d = diagnosed.failures();
    const auto &e = entry.failures();
    if (d.size() != e.size())
        return std::nullopt;
    double sum = 0;
    for (auto di = d.begin(), ei = e.begin(); di != d.end(); ++di, ++ei) {
        if (di->first != ei->first || di->second.health != ei->second.health)
            return std::nullopt;
        const double gap = std::fabs(di->second.value - ei->second.value);
        if (di->second.health == ModuleHealth::Stuck && gap > GaitSwitcher::kStuckTolerance)
            return std::nullopt;
        if (di->second.health == ModuleHealth::Weak && gap > GaitSwitcher::kWeakTolerance)
            return std::nullopt;
        if (di->second.health == ModuleHealth::Stuck || di->second.health == ModuleHealth::Weak)
            sum += gap;
    }
    return sum;
}

// The modes of a scenario without their values: a stuck angle estimated a
// little differently each period is no new diagnosis.
FailureScenario modesOf(const FailureScenario &s)
{
    FailureScenario out;
    for (const auto &[id, f] : s.failures())
        out.set(id, ModuleFailure{f.health, 0});
    return out;
}

std::string named(const FailureScenario &s)
{
    return s.isHealthy() ? std::string("healthy") : s.toString();
}

// "2:stuck=0.03" rather than seventeen digits, for the note people read.
std::string shortText(const FailureScenario &s)
{
    if (s.isHealthy())
        return "healthy";
    std::string text;
    for (const auto &[id, f] : s.failures()) {
        if (!text.empty())
            text += ',';
        text += std::to_string(id) + ':' + std::string(healthName(f.health));
        if (f.health == ModuleHealth::Stuck || f.health == ModuleHealth::Weak) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "=%.2f", std::fabs(f.value) < 0.005 ? 0.0 : f.value); // no "-0.00"
            text += buf;
        }
    }
    return text;
}

// Smoothstep: no jump in the targets or their rate at either end of the blend.
double smooth(double u)
{
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3 - 2 * u);
}
constexpr double kSmoothPeakRate = 1.5; // max of smooth'(u)

} // namespace

GaitSwitcher::GaitSwitcher(GaitLibrary library, double maxSlew)
    : m_library(std::move(library)), m_maxSlew(maxSlew), m_offset(std::size_t(std::max(0, m_library.moduleCount)), 0.0)
{
    restart();
}

const Gait &GaitSwitcher::startingGait() const
{
    if (const GaitLibraryEntry *healthy = m_library.find(FailureScenario{}))
        return healthy->gait;
    if (m_library.robust)
        return *m_library.robust;
    return m_library.entries.front().gait; // decodeLibraryBundle refuses a library with neither
}

void GaitSwitcher::restart()
{
    m_current = &startingGait();
    m_decision.reset();
    m_diagnosed = FailureScenario{};
    std::fill(m_offset.begin(), m_offset.end(), 0.0);
    m_switchTime = 0;
    m_blendSeconds = 0;
}

SwitchDecision GaitSwitcher::choose(const FailureScenario &diagnosed) const
{
    std::optional<std::size_t> best;
    double bestDistance = 0;
    for (std::size_t i = 0; i < m_library.entries.size(); ++i) {
        const auto d = distance(diagnosed, m_library.entries[i].scenario);
        if (d && (!best || *d < bestDistance)) {
            best = i;
            bestDistance = *d;
        }
    }
    if (best)
        return {SwitchChoice::Entry, static_cast<std::uint16_t>(*best),
                "entry " + std::to_string(*best) + " (" + named(m_library.entries[*best].scenario) + ") for diagnosed " +
                    shortText(diagnosed)};
    if (m_library.robust)
        return {SwitchChoice::Robust, 0, "no library gait for " + shortText(diagnosed) + ": the robust gait"};
    return {SwitchChoice::Kept, 0,
            "no library gait for " + shortText(diagnosed) + " and no robust gait: keeps the current gait"};
}

const Gait *GaitSwitcher::gaitOf(const SwitchDecision &d) const
{
    switch (d.choice) {
    case SwitchChoice::Entry: return &m_library.entries[d.entryIndex].gait;
    case SwitchChoice::Robust: return &*m_library.robust;
    case SwitchChoice::Kept: return m_current;
    }
    return m_current;
}

std::optional<GaitSwitched> GaitSwitcher::update(std::uint64_t nowUs, double gaitTime, const FailureScenario &diagnosed)
{
    const FailureScenario modes = modesOf(diagnosed);
    // The starting gait stands for the healthy diagnosis until something else is diagnosed.
    if (!m_decision && diagnosed.isHealthy())
        return std::nullopt;
    const SwitchDecision decision = choose(diagnosed);
    if (m_decision && decision.choice == m_decision->choice && decision.entryIndex == m_decision->entryIndex &&
        modes == m_diagnosed)
        return std::nullopt;
    const Gait *next = gaitOf(decision);
    if (next != m_current) {
        // From where the targets are now (mid-blend too) to the new gait's.
        std::vector<double> now(m_offset.size()), target(m_offset.size());
        targets(gaitTime, now);
        sine(*next, gaitTime, target);
        double gap = 0;
        for (std::size_t i = 0; i < m_offset.size(); ++i) {
            m_offset[i] = now[i] - target[i];
            gap = std::max(gap, std::fabs(m_offset[i]));
        }
        m_switchTime = gaitTime;
        m_blendSeconds = std::max(kMinBlendSeconds, kSmoothPeakRate * gap / (0.5 * m_maxSlew));
        m_current = next;
    }
    m_decision = decision;
    m_diagnosed = modes;
    return GaitSwitched{nowUs, diagnosed.toString(), decision.choice, decision.entryIndex, decision.note};
}

void GaitSwitcher::sine(const Gait &gait, double t, std::span<double> out) const
{
    // Each module's oscillator (f, A, phi; ParameterLayout), as RobotSession plays a gait.
    using L = ParameterLayout;
    const auto &q = gait.parameters;
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = L::phase(i) < q.size()
                     ? q[L::amplitude(i)] * std::sin(2 * std::numbers::pi * q[L::frequency(i)] * t + q[L::phase(i)])
                     : 0.0;
}

void GaitSwitcher::targets(double gaitTime, std::span<double> out) const
{
    sine(*m_current, gaitTime, out);
    if (m_blendSeconds <= 0)
        return;
    const double fade = 1 - smooth((gaitTime - m_switchTime) / m_blendSeconds);
    if (fade <= 0)
        return;
    for (std::size_t i = 0; i < out.size() && i < m_offset.size(); ++i)
        out[i] += fade * m_offset[i];
}

} // namespace loco
