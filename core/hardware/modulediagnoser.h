// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/failurescenario.h"

#include <cstdint>
#include <span>
#include <vector>

namespace loco {

// What the robot concluded about one module from its own joint readings.
struct ModuleDiagnosis
{
    ModuleHealth health = ModuleHealth::Healthy;
    double value = 0;            // stuck: the angle (rad); weak: the torque fraction left
    std::uint64_t onsetUs = 0;   // robot time the fault began (estimated)
    std::uint64_t sinceUs = 0;   // robot time it was diagnosed
    bool operator==(const ModuleDiagnosis &) const = default;
};

// The robot's own failure diagnosis (docs/protocol.md, "Diagnosis"): from
// each control period's commanded angles (after the motion limiter) and
// measured angles and rates it decides per module healthy, stuck (at which
// angle), limp or weak. Robot side and plain C++ (no Qt, no clock), so
// module firmware can follow it.
class ModuleDiagnoser final
{
public:
    explicit ModuleDiagnoser(int moduleCount);

    void observe(std::uint64_t nowUs, std::span<const double> commanded, std::span<const double> actual,
                 std::span<const double> rates);
    // Forget everything (a new motion, a reset of the body).
    void reset();

    const std::vector<ModuleDiagnosis> &modules() const { return m_modules; } // index moduleId - 1
    // The diagnosed failures as a scenario (healthy modules not listed).
    FailureScenario scenario() const;

private:
    std::vector<ModuleDiagnosis> m_modules;
};

} // namespace loco
