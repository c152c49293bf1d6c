#include "cpg.h"

#include "nonlinearcpg.h"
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

// Appends "<prefix><i>_<j>" for all i, j != i, row-major.
void appendPairs(std::vector<ParameterSpec> &specs, std::size_t m, const char *prefix,
                 double lower, double upper, const char *unit)
{
    for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
            if (j != i)
                specs.push_back({prefix + id(i) + "_" + id(j), lower, upper, unit});
        }
    }
}

} // namespace

std::size_t cpgParameterCount(CpgKind kind, int moduleCount)
{
    if (moduleCount < 1)
        return 0;
    const auto m = static_cast<std::size_t>(moduleCount);
    switch (kind) {
    case CpgKind::Sine:
        return 3 * m;
    case CpgKind::Nonlinear:
    case CpgKind::NonlinearTwoSided:
        return 2 * m * m + m;
    case CpgKind::FbNonlinear:
        return m * m + 2 * m;
    }
    return 0;
}

std::vector<ParameterSpec> cpgParameterSpecs(CpgKind kind, int moduleCount)
{
    std::vector<ParameterSpec> specs;
    const std::size_t count = cpgParameterCount(kind, moduleCount);
    if (count == 0)
        return specs;
    const auto m = static_cast<std::size_t>(moduleCount);
    specs.reserve(count);
    if (kind == CpgKind::Sine) {
        for (std::size_t i = 0; i < m; ++i) {
            specs.push_back({"f" + id(i), 0.0, kSineMaxFrequency, "Hz"});
            specs.push_back({"A" + id(i), 0.0, kMaxAngle, "rad"});
            specs.push_back({"phi" + id(i), 0.0, kTwoPi, "rad"});
        }
        return specs;
    }
    for (std::size_t i = 0; i < m; ++i) {
        specs.push_back({"f" + id(i), 0.0, kNonlinearMaxFrequency, "Hz"});
        specs.push_back({"R" + id(i), 0.0, kMaxAngle, "rad"});
        specs.push_back({"theta0_" + id(i), 0.0, kTwoPi, "rad"});
    }
    appendPairs(specs, m, "w", -1.0, 1.0, "");
    if (kind != CpgKind::FbNonlinear)
        appendPairs(specs, m, "phi", 0.0, kTwoPi, "rad");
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
