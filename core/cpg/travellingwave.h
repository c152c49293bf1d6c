// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpgkind.h"

#include <numbers>
#include <string>
#include <vector>

namespace loco {

// The forward wave the studio shows and scores by default (`loco gait wave`,
// the live view, the Failures dock's reference, `loco bench sim`).
struct WaveShape
{
    double c = -3.0;
    double amplitude = std::numbers::pi / 5;
    double frequency = 0.2; // Hz, the sine CPG's upper bound
};
inline constexpr WaveShape kForwardWave{};

// The thesis's hand-set travelling wave (2.2.1) as sine CPG parameters:
// equal amplitude and frequency, φ_i = π/c · i wrapped into [0, 2π).
std::vector<double> travellingWave(int modules, double c, double amplitude, double frequency);

// The same wave for any CPG kind: for the nonlinear kinds f_i, R_i = amplitude
// and θ_i(0) = π/c · i, uncoupled (every w_ij and φ_ij zero).
std::vector<double> travellingWave(CpgKind kind, int modules, double c, double amplitude, double frequency);

// kForwardWave as sine CPG parameters.
std::vector<double> forwardWave(int modules);

// How a gait made from a wave names its method in its provenance:
// "wave c=-3 amplitude=0.62831853071795862 frequency=0.20000000000000001".
std::string waveProvenance(double c, double amplitude, double frequency);

} // namespace loco
