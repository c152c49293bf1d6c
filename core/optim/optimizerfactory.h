// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "cpg/cpgkind.h"
#include "methodcoefficients.h"
#include "optimizer.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

inline constexpr std::string_view kMethods[] = {"pso", "fe-pso", "ga", "fe-ga", "cmaes", "hybrid"};

bool isMethod(std::string_view method);

// What the CLI and the studio use when the user does not choose, by
// measurement (docs/gaits.md): the thesis's methods stay as they are.
inline constexpr std::string_view kDefaultMethod = "cmaes";
inline constexpr bool kDefaultStructuredStarts = true;

// The reliability threshold r_min of thesis Table 4.1 for a robot (by the
// thesis's shape names) and CPG; nullopt where the thesis gives none.
std::optional<double> thesisReliabilityThreshold(std::string_view method, std::string_view robot, CpgKind kind);

struct MethodOptions
{
    std::optional<double> rMin;   // fe-pso, fe-ga: default Table 4.1, else 0.8 (PSO) / 0.7 (GA)
    std::optional<double> trueEvaluationFloor; // P'_E of fe-pso, fe-ga: default 0.6 (thesis)
    std::optional<double> vmax;   // pso, fe-pso: maximal particle speed (default 0.2, thesis 4.3.1)
    MethodCoefficients coefficients; // population size and coefficients the user changed
    // cmaes: start from the best of the structured gaits (structuredstarts.h)
    // instead of the box centre; OptimizationRun fills `starts` from it.
    bool structuredStarts = false;
    std::vector<Eigen::VectorXd> starts;
    // cmaes from starts: find the step size at the best start before
    // leaving it (CmaesSettings::startFitness). OptimizationRun sets it when
    // every candidate costs more than one simulation (failure training),
    // where the usual return to the start's level costs more generations
    // than the budget gives (docs/optimization.md).
    bool stepSearchAtStart = false;
};

// Initial CMA-ES step size (fraction of each range) from a structured start:
// smaller than the default 0.3, to search around the start rather than the box.
inline constexpr double kStartedSigma = 0.2;

// Builds an optimizer with the thesis's settings (4.2.1, 4.2.2).
std::unique_ptr<Optimizer> makeOptimizer(std::string_view method, const Bounds &bounds, std::uint64_t seed,
                                         std::string_view robot, CpgKind kind, const MethodOptions &options = {});

} // namespace loco
