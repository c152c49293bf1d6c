// SPDX-License-Identifier: GPL-3.0-or-later
#include "travellingwave.h"

#include "cpg.h"
#include "parameterlayout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace loco {

std::vector<double> travellingWave(int modules, double c, double amplitude, double frequency)
{
    const ParameterLayout layout(CpgKind::Sine, static_cast<std::size_t>(std::max(modules, 0)));
    std::vector<double> parameters(layout.size());
    for (std::size_t i = 0; i < layout.moduleCount(); ++i) {
        double phase = std::fmod(M_PI / c * static_cast<double>(i + 1), 2 * M_PI);
        if (phase < 0)
            phase += 2 * M_PI;
        parameters[layout.frequency(i)] = frequency;
        parameters[layout.amplitude(i)] = amplitude;
        parameters[layout.phase(i)] = phase;
    }
    return parameters;
}

std::vector<double> travellingWave(CpgKind kind, int modules, double c, double amplitude, double frequency)
{
    // The oscillators sit first in every kind's layout; the nonlinear kinds'
    // couplings stay zero.
    std::vector<double> parameters = travellingWave(modules, c, amplitude, frequency);
    parameters.resize(cpgParameterCount(kind, modules), 0.0);
    return parameters;
}

std::vector<double> forwardWave(int modules)
{
    return travellingWave(modules, kForwardWave.c, kForwardWave.amplitude, kForwardWave.frequency);
}

std::string waveProvenance(double c, double amplitude, double frequency)
{
    char text[128];
    std::snprintf(text, sizeof text, "wave c=%.17g amplitude=%.17g frequency=%.17g", c, amplitude, frequency);
    return text;
}

} // namespace loco
