#pragma once

#include "cpgkind.h"

#include <vector>

namespace loco {

// The thesis's hand-set travelling wave (2.2.1) as sine CPG parameters:
// equal amplitude and frequency, φ_i = π/c · i wrapped into [0, 2π).
std::vector<double> travellingWave(int modules, double c, double amplitude, double frequency);

// The same wave for any CPG kind: for the nonlinear kinds f_i, R_i = amplitude
// and θ_i(0) = π/c · i, uncoupled (every w_ij and φ_ij zero).
std::vector<double> travellingWave(CpgKind kind, int modules, double c, double amplitude, double frequency);

} // namespace loco
