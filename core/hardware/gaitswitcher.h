// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "messages.h"

#include "gait/gaitlibrary.h"
#include "sim/failurescenario.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace loco {

// Which gait of a library a diagnosis calls for.
struct SwitchDecision
{
    SwitchChoice choice = SwitchChoice::Kept;
    std::uint16_t entryIndex = 0; // Entry: the library entry
    std::string note;             // for people: what matched, or why nothing did
    bool operator==(const SwitchDecision &) const = default;
};

// The robot's gait library player (docs/protocol.md, "Gait libraries"):
// plays sine oscillators from a library, and when the diagnosed failure
// scenario changes, switches to the entry made for it, else to the robust
// gait, else keeps the current gait — blending from the current targets to
// the new gait's so the commands never jump. Plain C++ and no clock, as
// the rest of the robot's side.
class GaitSwitcher final
{
public:
    // A diagnosed stuck angle (rad) or weak fraction matches an entry's
    // within these.
    static constexpr double kStuckTolerance = 0.2;
    static constexpr double kWeakTolerance = 0.2;
    static constexpr double kMinBlendSeconds = 0.25;

    // `maxSlew` (rad/s, the motion limiter's): the blend's own motion stays
    // within half of it, the other half left for the gait.
    GaitSwitcher(GaitLibrary library, double maxSlew);
    // It points into its own library.
    GaitSwitcher(const GaitSwitcher &) = delete;
    GaitSwitcher &operator=(const GaitSwitcher &) = delete;

    // The gait a diagnosis calls for, by the matching rule (same modules
    // and modes; stuck and weak values within the tolerances; the closest
    // entry wins, the first on a tie).
    SwitchDecision choose(const FailureScenario &diagnosed) const;

    // Back to the starting gait (the healthy entry, else the robust gait)
    // without a blend: a new motion starts from rest.
    void restart();
    // One control period's diagnosis at `gaitTime` (s since the motion
    // began): the event to report when the choice or the diagnosed
    // modules and modes changed, nullopt otherwise.
    std::optional<GaitSwitched> update(std::uint64_t nowUs, double gaitTime, const FailureScenario &diagnosed);
    // The targets (rad, before the motion limiter) at `gaitTime`.
    void targets(double gaitTime, std::span<double> out) const;

    const GaitLibrary &library() const { return m_library; }
    const Gait &current() const { return *m_current; }
    // The starting gait: what a robot reports as its committed gait.
    const Gait &startingGait() const;
    // s the blend that began at the last switch lasts.
    double blendSeconds() const { return m_blendSeconds; }

private:
    const Gait *gaitOf(const SwitchDecision &d) const;
    void sine(const Gait &gait, double t, std::span<double> out) const;

    GaitLibrary m_library;
    double m_maxSlew;
    const Gait *m_current = nullptr;
    std::optional<SwitchDecision> m_decision; // nullopt: the starting gait, no diagnosis yet
    FailureScenario m_diagnosed;              // modes as last reported (values not compared)
    std::vector<double> m_offset;             // current targets − new gait's at the switch
    double m_switchTime = 0;
    double m_blendSeconds = 0;
};

} // namespace loco
