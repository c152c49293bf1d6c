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
    double value = 0;            // stuck: the angle (rad); weak: the share of its commanded motion it still makes
    std::uint64_t onsetUs = 0;   // robot time the fault began (estimated)
    std::uint64_t sinceUs = 0;   // robot time it was diagnosed
    bool operator==(const ModuleDiagnosis &) const = default;
};

// The servo the diagnoser expects and its thresholds (docs/protocol.md,
// "Diagnosis", says how each was measured). The servo's position loop
// (velocity = gain × error, capped) is what a healthy module follows.
struct DiagnoserSettings
{
    double servoGain = 5.0;        // 1/s, the module's position loop (SimConfig::gain)
    double maxJointSpeed = 3.2;    // rad/s, its velocity cap (SimConfig::maxJointSpeed)
    double hingeLimit = 1.5707963267948966; // rad, the hinge's mechanical stop
    double stopMargin = 0.05;      // rad from the stop that counts as lying on it
    double window = 0.25;          // s, time constant of the running averages
    double minDemand = 0.25;       // rad/s rms of expected motion below which nothing is judged
    double followRatio = 0.4;      // measured/expected motion above which a module follows
    double weakRatio = 0.15;       // ... between this and followRatio it is weak
    double stillWindow = 0.05;     // s, time constant of the mean |rate| that tells stuck from limp
    double stillRate = 0.05;       // rad/s mean |rate| below which a module that does not follow is stuck
    double confirm = 0.3;          // s a stuck suspicion must hold before it is a diagnosis ...
    double missedMotion = 0.75;    // rad ... and the motion it missed meanwhile (a leg the floor blocks misses less)
    double confirmMoving = 0.5;    // s for limp and weak: a healthy leg the floor pushes looks limp for a moment
    double reclassify = 1.0;       // s another mode must hold before a diagnosis changes mode
    double clear = 0.5;            // s of following again that clears a diagnosis
};

// The robot's own failure diagnosis (docs/protocol.md, "Diagnosis"): from
// each control period's commanded angles (after the motion limiter) and
// measured angles and rates it decides per module healthy, stuck (at which
// angle), limp or weak. Robot side and plain C++ (no Qt, no clock), so
// module firmware can follow it: a handful of numbers per module, no
// allocation in observe().
class ModuleDiagnoser final
{
public:
    explicit ModuleDiagnoser(int moduleCount, const DiagnoserSettings &settings = {});

    void observe(std::uint64_t nowUs, std::span<const double> commanded, std::span<const double> actual,
                 std::span<const double> rates);
    // Forget everything (a new motion, a reset of the body).
    void reset();

    const std::vector<ModuleDiagnosis> &modules() const { return m_modules; } // index moduleId - 1
    // The diagnosed failures as a scenario (healthy modules not listed).
    FailureScenario scenario() const;
    // Counts every change of any module's diagnosis: a cheap "did it change" for the telemetry.
    std::uint64_t changes() const { return m_changes; }

private:
    // Running averages and timers of one module.
    struct Track
    {
        double demand = 0;    // mean of u², u the rate a healthy servo would move at
        double follow = 0;    // mean of r·u
        double motion = 0;    // mean of |r| over the short stillWindow
        double angle = 0;     // mean angle (the stuck angle)
        ModuleHealth suspect = ModuleHealth::Healthy;
        double missed = 0;    // rad of motion missed since the suspicion began
        std::uint64_t suspectSinceUs = 0;
        std::uint64_t followingSinceUs = 0;
        std::uint64_t lastFollowedUs = 0;
        bool following = false;
    };

    void judge(std::size_t k, std::uint64_t nowUs, double actual, double missed);
    void diagnose(std::size_t k, const ModuleDiagnosis &d);

    DiagnoserSettings m_settings;
    std::vector<ModuleDiagnosis> m_modules;
    std::vector<Track> m_tracks;
    std::uint64_t m_lastUs = 0;
    bool m_started = false;
    std::uint64_t m_changes = 0;
};

} // namespace loco
