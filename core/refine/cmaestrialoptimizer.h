// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "trialoptimizer.h"

#include "optim/cmaes.h"

#include <vector>

namespace loco {

// The project's CMA-ES (optim/cmaes.h) one trial at a time, with σ0 = the
// step and the start's fitness known, so it first halves σ until a sample
// beats the start. A generation is told when its last sample is answered.
class CmaesTrialOptimizer final : public TrialOptimizer
{
public:
    CmaesTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                        const TrialSearchSettings &settings);

    RefineMethod method() const override { return RefineMethod::Cmaes; }
    std::optional<Eigen::VectorXd> next() override;
    void answer(double fitness) override;

private:
    Cmaes m_cmaes;
    int m_budget;
    int m_asked = 0;
    std::vector<Eigen::VectorXd> m_generation;
    std::vector<double> m_fitness;
};

} // namespace loco
