// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "objectivebridge.h"
#include "trialoptimizer.h"

#include <optional>
#include <thread>

namespace loco {

// NLopt's BOBYQA (Powell's quadratic trust region in a box, derivative
// free) with an initial step of `step` × range. NLopt calls its objective
// synchronously, so it runs on its own thread whose objective waits on an
// ObjectiveBridge for the caller's answer. The start's own evaluation, the
// first NLopt asks for, is answered with the known fitness, no trial.
class BobyqaTrialOptimizer final : public TrialOptimizer
{
public:
    BobyqaTrialOptimizer(const Bounds &bounds, const Eigen::VectorXd &start, double startFitness,
                         const TrialSearchSettings &settings);
    ~BobyqaTrialOptimizer() override; // cancels the worker and joins it

    RefineMethod method() const override { return RefineMethod::Bobyqa; }
    std::optional<Eigen::VectorXd> next() override;
    void answer(double fitness) override;

private:
    void run();

    Bounds m_bounds;
    Eigen::VectorXd m_start;
    double m_startFitness;
    TrialSearchSettings m_settings;
    ObjectiveBridge m_bridge;
    std::thread m_worker;
    std::optional<Eigen::VectorXd> m_pending;
    int m_answered = 0;
    bool m_done = false;
};

} // namespace loco
