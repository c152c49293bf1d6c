// SPDX-License-Identifier: GPL-3.0-or-later
#include "spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>

namespace loco {

namespace {

// FFTW's planner (and plan destruction) is not thread-safe; fftw_execute is.
std::mutex &plannerMutex()
{
    static std::mutex mutex;
    return mutex;
}

struct FftwFree
{
    void operator()(void *p) const { fftw_free(p); }
};

} // namespace

std::vector<double> amplitudeSpectrum(std::span<const double> samples, double sampleRate,
                                      std::vector<double> *frequencies)
{
    if (frequencies)
        frequencies->clear();
    const std::size_t n = samples.size();
    if (n < 2 || !(sampleRate > 0))
        return {};
    const std::size_t bins = n / 2 + 1;

    std::unique_ptr<double, FftwFree> in(fftw_alloc_real(n));
    std::unique_ptr<fftw_complex, FftwFree> out(fftw_alloc_complex(bins));
    fftw_plan plan = nullptr;
    {
        // FFTW_ESTIMATE: no timing runs, so the same plan (and bit-identical
        // output) every time, and the input is not overwritten while planning.
        const std::lock_guard lock(plannerMutex());
        plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.get(), out.get(), FFTW_ESTIMATE);
    }

    // Periodic Hann window: w = 0.5 (1 − cos(2πi/N)); its sum is N/2, the
    // coherent gain that scales a sine's peak back to its amplitude.
    double windowSum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * double(i) / double(n)));
        in.get()[i] = w * samples[i];
        windowSum += w;
    }
    fftw_execute(plan);
    {
        const std::lock_guard lock(plannerMutex());
        fftw_destroy_plan(plan);
    }

    std::vector<double> amplitude(bins);
    for (std::size_t k = 0; k < bins; ++k) {
        const double re = out.get()[k][0], im = out.get()[k][1];
        // One-sided: every bin but DC (and Nyquist for even N) holds half of
        // a sine's energy, the other half being its negative frequency.
        const bool single = k == 0 || (n % 2 == 0 && k == n / 2);
        amplitude[k] = (single ? 1.0 : 2.0) * std::hypot(re, im) / windowSum;
    }
    if (frequencies) {
        frequencies->resize(bins);
        for (std::size_t k = 0; k < bins; ++k)
            (*frequencies)[k] = double(k) * sampleRate / double(n);
    }
    return amplitude;
}

} // namespace loco
