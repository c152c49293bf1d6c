#include "travellingwave.h"

#include "cpg.h"

#include <cmath>
#include <cstdio>

namespace loco {

std::vector<double> travellingWave(int modules, double c, double amplitude, double frequency)
{
    std::vector<double> parameters;
    for (int i = 1; i <= modules; ++i) {
        double phase = std::fmod(M_PI / c * i, 2 * M_PI);
        if (phase < 0)
            phase += 2 * M_PI;
        parameters.insert(parameters.end(), {frequency, amplitude, phase});
    }
    return parameters;
}

std::vector<double> travellingWave(CpgKind kind, int modules, double c, double amplitude, double frequency)
{
    std::vector<double> parameters = travellingWave(modules, c, amplitude, frequency);
    parameters.resize(cpgParameterCount(kind, modules), 0.0); // the nonlinear kinds' couplings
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
