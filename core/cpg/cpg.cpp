// SPDX-License-Identifier: GPL-3.0-or-later
#include "cpg.h"

#include "nonlinearcpg.h"
#include "parameterlayout.h"
#include "sinecpg.h"

#include <cmath>
#include <numbers>

namespace loco {

namespace {

// Box bounds of thesis 4.2.3 and 4.2.4.
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxAngle = std::numbers::pi / 5.0;
constexpr double kSineMaxFrequency = 0.2;
constexpr double kNonlinearMaxFrequency = 0.15;

std::string id(std::size_t index)
{
    return std::to_string(index + 1);
}

} // namespace

std::size_t cpgParameterCount(CpgKind kind, int moduleCount)
{
    if (moduleCount < 1)
        return 0;
    return ParameterLayout(kind, static_cast<std::size_t>(moduleCount)).size();
}

std::vector<ParameterSpec> cpgParameterSpecs(CpgKind kind, int moduleCount)
{
    std::vector<ParameterSpec> specs;
    const std::size_t count = cpgParameterCount(kind, moduleCount);
    if (count == 0)
        return specs;
    const auto m = static_cast<std::size_t>(moduleCount);
    const ParameterLayout layout(kind, m);
    specs.resize(count);
    const bool sine = kind == CpgKind::Sine;
    for (std::size_t i = 0; i < m; ++i) {
        specs[layout.frequency(i)] = {"f" + id(i), 0.0, sine ? kSineMaxFrequency : kNonlinearMaxFrequency, "Hz"};
        specs[layout.amplitude(i)] = {(sine ? "A" : "R") + id(i), 0.0, kMaxAngle, "rad"};
        specs[layout.phase(i)] = {(sine ? "phi" : "theta0_") + id(i), 0.0, kTwoPi, "rad"};
    }
    for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
            if (j == i)
                continue;
            if (layout.hasWeights())
                specs[layout.weight(i, j)] = {"w" + id(i) + "_" + id(j), -1.0, 1.0, ""};
            if (layout.hasPhaseBiases())
                specs[layout.phaseBias(i, j)] = {"phi" + id(i) + "_" + id(j), 0.0, kTwoPi, "rad"};
        }
    }
    return specs;
}

std::unique_ptr<Cpg> makeCpg(CpgKind kind, int moduleCount, std::span<const double> parameters)
{
    const std::size_t count = cpgParameterCount(kind, moduleCount);
    if (count == 0 || parameters.size() != count)
        return nullptr;
    for (double value : parameters) {
        if (!std::isfinite(value))
            return nullptr;
    }
    if (kind == CpgKind::Sine)
        return std::make_unique<SineCpg>(moduleCount, parameters);
    return std::make_unique<NonlinearCpg>(kind, moduleCount, parameters);
}

} // namespace loco
