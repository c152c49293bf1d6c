// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace loco {

// What the emulator does to frames, for tests: shares (0..1) of frames to
// drop, damage or hold back, in both directions, and a link cut after a
// number of received bytes (on the first connection only, so the client's
// reconnection can succeed).
struct FaultSettings
{
    double drop = 0;
    double corrupt = 0;
    double delay = 0;
    int delayMs = 50;
    long long disconnectAfter = 0; // bytes received; 0: never
    std::uint64_t seed = 1;
};

// Decides each frame's fate with a seeded generator, so a failing test
// run can be repeated.
class FaultInjector final
{
public:
    enum class Action { Pass, Drop, Corrupt, Delay };

    explicit FaultInjector(const FaultSettings &settings);

    Action decide();
    // Flips one bit somewhere in the frame.
    void damage(std::vector<std::uint8_t> &bytes);
    const FaultSettings &settings() const { return m_settings; }
    bool active() const { return m_settings.drop > 0 || m_settings.corrupt > 0 || m_settings.delay > 0; }

    long long dropped() const { return m_dropped; }
    long long corrupted() const { return m_corrupted; }
    long long delayed() const { return m_delayed; }

private:
    FaultSettings m_settings;
    std::mt19937_64 m_random;
    long long m_dropped = 0;
    long long m_corrupted = 0;
    long long m_delayed = 0;
};

} // namespace loco
