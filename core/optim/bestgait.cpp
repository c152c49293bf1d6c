// SPDX-License-Identifier: GPL-3.0-or-later
#include "bestgait.h"

namespace loco {

Gait bestGait(const OptimizationRun &run)
{
    const LocomotionProblem &p = run.problem();
    const OptimizerStats stats = run.optimizer().stats();
    const Eigen::VectorXd best = stats.best.size() > 0 ? p.cpgParameters(stats.best) : stats.best;
    Gait gait = gaitFor(p.organism(), p.kind(), std::vector<double>(best.data(), best.data() + best.size()));
    gait.task = p.settings().task;
    gait.weights = p.settings().weights;
    gait.duration = p.settings().duration;
    gait.config = p.config();
    gait.fitness = stats.bestFitness;
    gait.provenance.method = run.method();
    gait.provenance.seed = run.seed();
    gait.provenance.trueEvaluations = run.trueEvaluations();
    // What the fitness aggregates over, so a view can score the gait under
    // the same scenarios rather than show a sum beside single runs.
    const FailureTraining &training = p.training();
    if (training.mode != FailureTraining::Mode::None) {
        TrainingRecord record;
        record.failures = training.toString();
        record.aggregate = std::string(aggregateName(training.aggregate));
        record.scenarios = training.mode == FailureTraining::Mode::Scenarios
                               ? training.scenarios
                               : stuckCombinations(p.organism().moduleCount(), training.maxFailed);
        gait.training = std::move(record);
    }
    if (p.ranges()) {
        gait.simRanges = p.ranges();
        gait.drawnPhysics = p.drawnPhysics();
    }
    gait.provenance.settings = run.settingsText() + (p.sharing() ? " sharing=mirror" : "") + " iterations=" + std::to_string(run.iteration())
                               + " true_evaluations=" + std::to_string(run.trueEvaluations())
                               + (p.training().mode == FailureTraining::Mode::None
                                      ? std::string()
                                      : " (fitness is the " + std::string(aggregateName(p.training().aggregate))
                                            + " over the training scenarios)")
                               + (p.ranges() ? " (fitness is the " + std::string(rangesAggregateName(p.ranges()->aggregate))
                                                   + " over " + std::to_string(p.physicsCount()) + " drawn physics)"
                                             : std::string());
    return gait;
}

} // namespace loco
