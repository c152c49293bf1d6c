// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "worldsnapshot.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace loco {

// What is wrong with one module (thesis 2.1.2, 4.3.3).
struct ModuleFailure
{
    ModuleHealth health = ModuleHealth::Healthy;
    // stuck: the angle it is stuck at (rad, default 0, the thesis's case);
    // weak: the fraction of the torque limit left (0..1).
    double value = 0;

    bool operator==(const ModuleFailure &) const = default;
};

// Module id → failure; modules not listed are healthy. Written as text
// `MODULE:STATE[=VALUE],...`, e.g. `2:stuck=0,4:limp,5:weak=0.3`.
class FailureScenario final
{
public:
    FailureScenario() = default;

    void set(int moduleId, ModuleFailure failure);
    ModuleFailure failure(int moduleId) const;
    const std::map<int, ModuleFailure> &failures() const { return m_failures; }
    bool isHealthy() const { return m_failures.empty(); }

    // Canonical text form; "" for a healthy robot.
    std::string toString() const;
    // Parses the text form; errors (of no file, line 1) name the column of
    // the offending entry. moduleCount > 0 also checks that every module id exists.
    static Result<FailureScenario> parse(std::string_view text, int moduleCount);

    bool operator==(const FailureScenario &) const = default;

private:
    std::map<int, ModuleFailure> m_failures;
};

std::string_view healthName(ModuleHealth h);

} // namespace loco
