// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialoptimizer.h"

#include "bobyqatrialoptimizer.h"
#include "cmaestrialoptimizer.h"
#include "lipotrialoptimizer.h"

namespace loco {

std::string_view refineMethodName(RefineMethod method)
{
    switch (method) {
    case RefineMethod::Cmaes: return "cmaes";
    case RefineMethod::Bobyqa: return "bobyqa";
    case RefineMethod::Lipo: return "lipo";
    }
    return "cmaes";
}

std::optional<RefineMethod> refineMethodFromName(std::string_view name)
{
    for (RefineMethod m : {RefineMethod::Cmaes, RefineMethod::Bobyqa, RefineMethod::Lipo})
        if (refineMethodName(m) == name)
            return m;
    return std::nullopt;
}

std::unique_ptr<TrialOptimizer> makeTrialOptimizer(RefineMethod method, const Bounds &bounds,
                                                   const Eigen::VectorXd &start, double startFitness,
                                                   const TrialSearchSettings &settings)
{
    const Eigen::VectorXd inside = bounds.clamp(start);
    switch (method) {
    case RefineMethod::Cmaes: return std::make_unique<CmaesTrialOptimizer>(bounds, inside, startFitness, settings);
    case RefineMethod::Bobyqa: return std::make_unique<BobyqaTrialOptimizer>(bounds, inside, startFitness, settings);
    case RefineMethod::Lipo: return std::make_unique<LipoTrialOptimizer>(bounds, inside, startFitness, settings);
    }
    return nullptr;
}

} // namespace loco
