// SPDX-License-Identifier: GPL-3.0-or-later
#include "probeset.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace loco {

const char *probeKindName(ProbeKind kind)
{
    switch (kind) {
    case ProbeKind::Step: return "step";
    case ProbeKind::Chirp: return "chirp";
    case ProbeKind::Gait: return "gait";
    }
    return "step";
}

namespace {

constexpr double kStepAngle = 0.6;      // rad: well inside every hinge's range, far enough to saturate speed
constexpr double kChirpAmplitude = 0.5; // rad
constexpr double kChirpLow = 0.2;       // Hz
constexpr double kChirpHigh = 2.0;      // Hz

int samples(double seconds, double period)
{
    return static_cast<int>(std::lround(seconds / period));
}

// Holds `angle` on `module` for `seconds`, every other module at 0.
void hold(Probe &probe, int moduleCount, int module, double angle, double seconds)
{
    for (int k = 0, n = samples(seconds, probe.period); k < n; ++k) {
        std::vector<double> targets(static_cast<std::size_t>(moduleCount), 0.0);
        targets[static_cast<std::size_t>(module)] = angle;
        probe.targets.push_back(std::move(targets));
    }
}

Probe stepProbe(int moduleCount, int module, double period, double dwell)
{
    Probe probe{"step-" + std::to_string(module), ProbeKind::Step, module, period, {}};
    // A quiet start: the replay begins at rest, so does the robot.
    hold(probe, moduleCount, module, 0.0, dwell / 3);
    hold(probe, moduleCount, module, kStepAngle, dwell);
    hold(probe, moduleCount, module, -kStepAngle, dwell);
    hold(probe, moduleCount, module, 0.0, dwell);
    return probe;
}

// A linear sweep: phase 2π(f0 t + (f1 − f0) t² / 2T), faded in and out over
// half a second so the first and last targets are 0 (no step hides in it).
Probe chirpProbe(int moduleCount, int module, double period, double seconds)
{
    Probe probe{"chirp-" + std::to_string(module), ProbeKind::Chirp, module, period, {}};
    const int n = samples(seconds, period);
    for (int k = 0; k < n; ++k) {
        const double t = k * period;
        const double phase = 2 * std::numbers::pi * (kChirpLow * t + (kChirpHigh - kChirpLow) * t * t / (2 * seconds));
        const double fade = std::min({1.0, t / 0.5, (seconds - t) / 0.5});
        std::vector<double> targets(static_cast<std::size_t>(moduleCount), 0.0);
        targets[static_cast<std::size_t>(module)] = kChirpAmplitude * std::max(0.0, fade) * std::sin(phase);
        probe.targets.push_back(std::move(targets));
    }
    return probe;
}

struct Wave
{
    double amplitude; // rad
    double frequency; // Hz
    double lag;       // rad of phase between neighbouring modules
};

// A travelling sine wave, faded in over the first second.
Probe gaitProbe(int moduleCount, int index, const Wave &wave, double period, double seconds)
{
    Probe probe{"gait-" + std::to_string(index), ProbeKind::Gait, -1, period, {}};
    for (int k = 0, n = samples(seconds, period); k < n; ++k) {
        const double t = k * period;
        const double fade = std::min(1.0, t);
        std::vector<double> targets;
        for (int m = 0; m < moduleCount; ++m)
            targets.push_back(fade * wave.amplitude * std::sin(2 * std::numbers::pi * wave.frequency * t - wave.lag * m));
        probe.targets.push_back(std::move(targets));
    }
    return probe;
}

} // namespace

std::vector<Probe> calibrationProbes(int moduleCount, double period, ProbeLength length)
{
    const bool quick = length == ProbeLength::Quick;
    std::vector<Probe> probes;
    for (int m = 0; m < moduleCount; ++m)
        probes.push_back(stepProbe(moduleCount, m, period, quick ? 0.6 : 1.5));
    if (quick) {
        probes.push_back(chirpProbe(moduleCount, moduleCount / 2, period, 4.0));
    } else {
        for (int m = 0; m < moduleCount; ++m)
            probes.push_back(chirpProbe(moduleCount, m, period, 6.0));
    }
    // Slow and wide, fast and short, and a wave running the other way:
    // friction shows in how far each carries the body.
    const Wave waves[] = {{0.7, 0.6, 1.0}, {0.5, 1.2, 1.5}, {0.6, 0.9, -1.2}};
    const int gaits = quick ? 2 : 3;
    for (int g = 0; g < gaits; ++g)
        probes.push_back(gaitProbe(moduleCount, g, waves[g], period, quick ? 4.0 : 6.0));
    return probes;
}

} // namespace loco
