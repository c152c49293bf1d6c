// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizerfactory.h"

#include "cmaes.h"
#include "startedoptimizer.h"
#include "geneticalgorithm.h"
#include "hybridoptimizer.h"
#include "particleswarm.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace loco {

namespace {

struct ThesisRow
{
    std::string_view robot;
    double psoSine, psoNonlinear, gaSine, gaNonlinear;
};

// Thesis Table 4.1: selected reliability thresholds r_min.
constexpr std::array<ThesisRow, 5> kTable41{{
    {"snake3", 0.8, 0.9, 0.75, 0.65},
    {"snake4", 0.8, 0.8, 0.65, 0.65},
    {"snake5", 0.8, 0.9, 0.7, 0.7},
    {"cross", 0.8, 0.85, 0.7, 0.65},
    {"s-shape", 0.85, 0.9, 0.65, 0.65},
}};

} // namespace

bool isMethod(std::string_view method)
{
    return std::find(std::begin(kMethods), std::end(kMethods), method) != std::end(kMethods);
}

std::optional<double> thesisReliabilityThreshold(std::string_view method, std::string_view robot, CpgKind kind)
{
    if (kind != CpgKind::Sine && kind != CpgKind::Nonlinear)
        return std::nullopt; // the thesis's Table 4.1 covers only these two
    for (const ThesisRow &row : kTable41) {
        if (row.robot != robot)
            continue;
        const bool sine = kind == CpgKind::Sine;
        if (method == "fe-pso")
            return sine ? row.psoSine : row.psoNonlinear;
        if (method == "fe-ga")
            return sine ? row.gaSine : row.gaNonlinear;
    }
    return std::nullopt;
}

std::unique_ptr<Optimizer> makeOptimizer(std::string_view method, const Bounds &bounds, std::uint64_t seed,
                                         std::string_view robot, CpgKind kind, const MethodOptions &options)
{
    const auto rMin = [&](double fallback) {
        return options.rMin.value_or(thesisReliabilityThreshold(method, robot, kind).value_or(fallback));
    };
    if (method == "pso" || method == "fe-pso") {
        PsoSettings settings;
        settings.fitnessEstimation = method == "fe-pso";
        settings.rMin = rMin(0.8);
        settings.trueEvaluationFloor = options.trueEvaluationFloor.value_or(settings.trueEvaluationFloor);
        settings.vmax = options.vmax.value_or(settings.vmax);
        const MethodCoefficients &c = options.coefficients;
        settings.particles = c.population.value_or(settings.particles);
        settings.c1 = c.c1.value_or(settings.c1);
        settings.c2 = c.c2.value_or(settings.c2);
        settings.inertia = c.inertia.value_or(settings.inertia);
        return std::make_unique<ParticleSwarm>(bounds, settings, seed);
    }
    if (method == "ga" || method == "fe-ga") {
        GaSettings settings;
        settings.fitnessEstimation = method == "fe-ga";
        settings.rMin = rMin(0.7);
        settings.trueEvaluationFloor = options.trueEvaluationFloor.value_or(settings.trueEvaluationFloor);
        const MethodCoefficients &c = options.coefficients;
        settings.population = c.population.value_or(settings.population);
        settings.mutationRate = c.mutationRate.value_or(settings.mutationRate);
        settings.keepFraction = c.keepFraction.value_or(settings.keepFraction);
        return std::make_unique<GeneticAlgorithm>(bounds, settings, seed);
    }
    CmaesSettings cmaes;
    cmaes.lambda = options.coefficients.population.value_or(cmaes.lambda);
    if (method == "cmaes" && !options.starts.empty()) {
        cmaes.sigma0 = options.coefficients.sigma0.value_or(kStartedSigma);
        const bool stepSearch = options.stepSearchAtStart;
        return std::make_unique<StartedOptimizer>(bounds, options.starts, [bounds, seed, cmaes, stepSearch](
                                                                              const Eigen::VectorXd &start, double startFitness) {
            CmaesSettings settings = cmaes;
            settings.start = start;
            // NaN never wins the choice of start unless every start is NaN: then the usual search.
            if (stepSearch && std::isfinite(startFitness))
                settings.startFitness = startFitness;
            return std::make_unique<Cmaes>(bounds, settings, seed);
        });
    }
    cmaes.sigma0 = options.coefficients.sigma0.value_or(cmaes.sigma0);
    if (method == "cmaes")
        return std::make_unique<Cmaes>(bounds, cmaes, seed);
    if (method == "hybrid")
        return std::make_unique<HybridOptimizer>(bounds, HybridSettings{}, seed);
    return nullptr;
}

} // namespace loco
