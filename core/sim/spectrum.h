// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <vector>

namespace loco {

// One-sided amplitude spectrum of a real signal through FFTW's r2c transform
// with a Hann window: bin k of the result is the amplitude (in the signal's
// unit, a pure sine of amplitude A peaks at ≈A) at frequency k·sampleRate/N,
// k = 0..N/2. `frequencies`, when given, receives those frequencies (Hz).
// Fewer than two samples or a non-positive rate give empty vectors.
// Safe to call from any thread: FFTW plans are made under a mutex.
std::vector<double> amplitudeSpectrum(std::span<const double> samples, double sampleRate,
                                      std::vector<double> *frequencies = nullptr);

} // namespace loco
