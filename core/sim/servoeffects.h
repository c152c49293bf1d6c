// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>

namespace loco {

// What a real servo does that neither simulator models (docs/robot-profile.md):
// each is 0 (off) by default, and an effect that is off leaves the plant's
// numbers untouched to the last bit.
struct ServoEffects
{
    double latencyMs = 0;      // ms from a command to the servo acting on it
    double backlashRad = 0;    // rad of play between the motor and the output
    double deadbandRad = 0;    // rad of error the servo does not act on
    double angleNoiseRad = 0;  // rad, standard deviation of the reported angle's noise
    double encoderStepRad = 0; // rad, the reported angle's resolution
    std::uint64_t seed = 1;    // of the noise: the same seed, the same noise

    bool any() const
    {
        return latencyMs > 0 || backlashRad > 0 || deadbandRad > 0 || angleNoiseRad > 0 || encoderStepRad > 0;
    }
    bool operator==(const ServoEffects &) const = default;
};

} // namespace loco
