// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "trialoptimizer.h"

#include <memory>

namespace loco {

// dlib's global search (MaxLIPO with a trust region, the engine of
// find_max_global) over the box around the start: the start ± 2 × step ×
// range, inside the bounds, with the start's trial as its first
// evaluation. It is used through its own ask/tell interface
// (global_function_search) rather than find_max_global, whose loop tunes
// its Monte Carlo sampling by the wall-clock time of each call and would
// make the candidates depend on how long a trial took (docs/refinement.md).
class LipoTrialOptimizer final : public TrialOptimizer
{
public:
    LipoTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                       const TrialSearchSettings &settings);
    ~LipoTrialOptimizer() override;

    RefineMethod method() const override { return RefineMethod::Lipo; }
    std::optional<Eigen::VectorXd> next() override;
    void answer(double fitness) override;

    // The box it searches (the trust region around the start).
    const Bounds &searchBox() const { return m_box; }

private:
    struct Search; // dlib's types, kept out of this header (dlib is heavy to include)

    Bounds m_box;
    int m_budget;
    int m_answered = 0;
    std::unique_ptr<Search> m_search;
};

} // namespace loco
