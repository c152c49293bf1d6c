// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurescenario.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace loco {

std::string_view healthName(ModuleHealth h)
{
    switch (h) {
    case ModuleHealth::Healthy: return "healthy";
    case ModuleHealth::Stuck: return "stuck";
    case ModuleHealth::Limp: return "limp";
    case ModuleHealth::Weak: return "weak";
    }
    return "healthy";
}

void FailureScenario::set(int moduleId, ModuleFailure failure)
{
    if (failure.health == ModuleHealth::Healthy)
        m_failures.erase(moduleId);
    else
        m_failures[moduleId] = failure;
}

ModuleFailure FailureScenario::failure(int moduleId) const
{
    const auto it = m_failures.find(moduleId);
    return it == m_failures.end() ? ModuleFailure{} : it->second;
}

std::string FailureScenario::toString() const
{
    std::string text;
    for (const auto &[id, f] : m_failures) {
        if (!text.empty())
            text += ',';
        text += std::to_string(id) + ':' + std::string(healthName(f.health));
        if (f.health == ModuleHealth::Stuck || f.health == ModuleHealth::Weak) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "=%.17g", f.value);
            text += buf;
        }
    }
    return text;
}

namespace {

bool parseNumber(std::string_view s, double &out)
{
    if (s.empty())
        return false;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(out);
}

} // namespace

Result<FailureScenario> FailureScenario::parse(std::string_view text, int moduleCount)
{
    FailureScenario scenario;
    std::size_t pos = 0;
    auto fail = [&](std::size_t column, std::string message) {
        return Error{"", 1, static_cast<int>(column + 1), std::move(message)};
    };
    if (text.empty())
        return scenario;
    while (pos <= text.size()) {
        const std::size_t end = std::min(text.find(',', pos), text.size());
        const std::string_view entry = text.substr(pos, end - pos);
        const std::size_t colon = entry.find(':');
        if (colon == std::string_view::npos)
            return fail(pos, "expected MODULE:STATE, e.g. 2:stuck=0, got '" + std::string(entry) + "'");
        int id = 0;
        const std::string_view idText = entry.substr(0, colon);
        const auto [ptr, ec] = std::from_chars(idText.data(), idText.data() + idText.size(), id);
        if (ec != std::errc() || ptr != idText.data() + idText.size() || id < 1)
            return fail(pos, "expected a module number before ':', got '" + std::string(idText) + "'");
        if (moduleCount > 0 && id > moduleCount)
            return fail(pos, "module " + std::to_string(id) + " does not exist (the robot has "
                                 + std::to_string(moduleCount) + " modules)");
        if (scenario.m_failures.count(id) != 0)
            return fail(pos, "module " + std::to_string(id) + " is listed twice");
        std::string_view state = entry.substr(colon + 1);
        std::string_view value;
        const std::size_t eq = state.find('=');
        const bool hasValue = eq != std::string_view::npos;
        if (hasValue) {
            value = state.substr(eq + 1);
            state = state.substr(0, eq);
        }
        const std::size_t valueColumn = pos + colon + 1 + (hasValue ? eq + 1 : 0);
        ModuleFailure f;
        if (state == "healthy" || state == "limp") {
            if (hasValue)
                return fail(valueColumn, "'" + std::string(state) + "' takes no value");
            f.health = state == "limp" ? ModuleHealth::Limp : ModuleHealth::Healthy;
        } else if (state == "stuck") {
            f.health = ModuleHealth::Stuck;
            f.value = 0;
            if (hasValue && !parseNumber(value, f.value))
                return fail(valueColumn, "expected the stuck angle in radians, got '" + std::string(value) + "'");
            if (std::fabs(f.value) > M_PI / 2)
                return fail(valueColumn, "a hinge can be stuck only within -pi/2..pi/2 rad");
        } else if (state == "weak") {
            f.health = ModuleHealth::Weak;
            if (!hasValue || !parseNumber(value, f.value) || f.value < 0 || f.value > 1)
                return fail(valueColumn, "weak needs the fraction of torque left, 0..1, e.g. weak=0.3");
        } else {
            return fail(pos + colon + 1, "unknown state '" + std::string(state)
                                             + "' (expected healthy, stuck[=ANGLE], limp or weak=FRACTION)");
        }
        scenario.set(id, f);
        if (f.health == ModuleHealth::Healthy)
            scenario.m_failures.erase(id);
        pos = end + 1;
    }
    return scenario;
}

} // namespace loco
