// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/bounds.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace loco {

// The few-trial methods (docs/refinement.md says why each and which wins).
enum class RefineMethod { Cmaes, Bobyqa, Lipo };

std::string_view refineMethodName(RefineMethod method); // "cmaes", "bobyqa", "lipo"
std::optional<RefineMethod> refineMethodFromName(std::string_view name);

// How one few-trial search runs: everything a record must repeat to
// replay it.
struct TrialSearchSettings
{
    // Candidates the method may ask for, the start's own trial not counted.
    int candidates = 19;
    // The first step as a fraction of each parameter's box range: CMA-ES's
    // σ0, BOBYQA's initial step; the LIPO search's box is the start ± 2×
    // this (docs/refinement.md, "Step").
    double step = 0.1;
    std::uint64_t seed = 1;
};

// A search that maximises a trial fitness f(x) inside a box from a start of
// known fitness, one trial at a time: next() names the point to try, answer()
// gives its fitness. A trial is real time on a robot, so the budget is tens
// of trials; the methods are deterministic given the seed and the answers.
class TrialOptimizer
{
public:
    virtual ~TrialOptimizer() = default;

    virtual RefineMethod method() const = 0;
    // The next point to try, inside the box; nullopt when the budget is
    // spent or the method has converged. Called again before answer(), it
    // returns the same point.
    virtual std::optional<Eigen::VectorXd> next() = 0;
    // The fitness of the point next() gave last.
    virtual void answer(double fitness) = 0;
};

// `start` is inside `bounds` (clamped otherwise) and `startFitness` its
// measured trial fitness.
std::unique_ptr<TrialOptimizer> makeTrialOptimizer(RefineMethod method, const Bounds &bounds,
                                                   const Eigen::VectorXd &start, double startFitness,
                                                   const TrialSearchSettings &settings);

} // namespace loco
