#include "optimizerfactory.h"

#include "cmaes.h"
#include "startedoptimizer.h"
#include "geneticalgorithm.h"
#include "hybridoptimizer.h"
#include "particleswarm.h"

#include <algorithm>
#include <array>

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
        return std::make_unique<ParticleSwarm>(bounds, settings, seed);
    }
    if (method == "ga" || method == "fe-ga") {
        GaSettings settings;
        settings.fitnessEstimation = method == "fe-ga";
        settings.rMin = rMin(0.7);
        settings.trueEvaluationFloor = options.trueEvaluationFloor.value_or(settings.trueEvaluationFloor);
        return std::make_unique<GeneticAlgorithm>(bounds, settings, seed);
    }
    if (method == "cmaes" && !options.starts.empty()) {
        return std::make_unique<StartedOptimizer>(bounds, options.starts, [bounds, seed](const Eigen::VectorXd &start) {
            CmaesSettings settings;
            settings.start = start;
            settings.sigma0 = kStartedSigma;
            return std::make_unique<Cmaes>(bounds, settings, seed);
        });
    }
    if (method == "cmaes")
        return std::make_unique<Cmaes>(bounds, CmaesSettings{}, seed);
    if (method == "hybrid")
        return std::make_unique<HybridOptimizer>(bounds, HybridSettings{}, seed);
    return nullptr;
}

} // namespace loco
