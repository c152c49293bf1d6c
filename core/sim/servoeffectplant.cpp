// SPDX-License-Identifier: GPL-3.0-or-later
#include "servoeffectplant.h"

#include <cmath>
#include <numbers>

namespace loco {

namespace {

// SplitMix64: small, fast, and the same sequence on every platform (the
// standard library's distributions are not).
std::uint64_t nextRandom(std::uint64_t &state)
{
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

// Uniform in (0, 1]: never 0, so its logarithm is finite.
double unitInterval(std::uint64_t &state)
{
    return (double(nextRandom(state) >> 11) + 1.0) * 0x1.0p-53;
}

} // namespace

ServoEffectPlant::ServoEffectPlant(std::unique_ptr<RobotPlant> inner, const ServoEffects &effects)
    : m_inner(std::move(inner)), m_effects(effects),
      m_delaySteps(int(std::lround(effects.latencyMs / 1000.0 / m_inner->dt())))
{
    clearState();
    m_random = m_effects.seed;
    report();
}

void ServoEffectPlant::clearState()
{
    const auto m = static_cast<std::size_t>(m_inner->moduleCount());
    m_queue.assign(static_cast<std::size_t>(m_delaySteps), std::vector<double>(m, 0.0)); // the rest pose's commands
    m_output.assign(m, 0.0);
    m_held.assign(m, std::nullopt);
    m_effective.assign(m, 0.0);
}

void ServoEffectPlant::reset()
{
    m_inner->reset();
    clearState();
    report();
}

double ServoEffectPlant::gaussian()
{
    // Box–Muller, both values used.
    if (m_spareGaussian) {
        const double g = *m_spareGaussian;
        m_spareGaussian.reset();
        return g;
    }
    const double r = std::sqrt(-2.0 * std::log(unitInterval(m_random)));
    const double phi = 2.0 * std::numbers::pi * unitInterval(m_random);
    m_spareGaussian = r * std::sin(phi);
    return r * std::cos(phi);
}

void ServoEffectPlant::step(std::span<const double> targets)
{
    const auto m = static_cast<std::size_t>(m_inner->moduleCount());
    std::vector<double> command(m, 0.0);
    for (std::size_t k = 0; k < m && k < targets.size(); ++k)
        command[k] = targets[k];
    if (m_delaySteps > 0) {
        m_queue.push_back(std::move(command));
        command = std::move(m_queue.front());
        m_queue.pop_front();
    }
    const std::vector<double> &trueAngles = m_inner->angles();
    const double play = m_effects.backlashRad / 2;
    const double band = m_effects.deadbandRad;
    for (std::size_t k = 0; k < m; ++k) {
        double target = command[k];
        if (play > 0) {
            // The play operator: the output moves only when the motor pushes
            // it from one side of the gap or the other.
            if (target > m_output[k] + play)
                m_output[k] = target - play;
            else if (target < m_output[k] - play)
                m_output[k] = target + play;
            target = m_output[k];
        }
        if (band > 0) {
            if (std::fabs(target - trueAngles[k]) <= band) {
                if (!m_held[k])
                    m_held[k] = trueAngles[k];
                target = *m_held[k];
            } else {
                m_held[k].reset();
            }
        }
        m_effective[k] = target;
    }
    m_inner->step(m_effective);
    report();
}

void ServoEffectPlant::report()
{
    m_reported = m_inner->angles();
    for (double &a : m_reported) {
        if (m_effects.angleNoiseRad > 0)
            a += m_effects.angleNoiseRad * gaussian();
        if (m_effects.encoderStepRad > 0)
            a = m_effects.encoderStepRad * std::round(a / m_effects.encoderStepRad);
    }
}

} // namespace loco
