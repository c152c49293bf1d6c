// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "evaluator.h"
#include "failuretraining.h"
#include "fitness/evaluation.h"
#include "mirrorsharing.h"
#include "organism/organism.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace loco {

// What is optimized: an organism, a CPG kind, a task with its duration, the
// physics, and how failures take part in training. Turns candidate parameter
// vectors into fitness values by simulating each under each scenario.
class LocomotionProblem final
{
public:
    // With `mirrorSharing` (sine only, and only for a robot with mirrored
    // pairs, which the request checks; a broken contract otherwise) candidates are the reduced
    // vectors of MirrorSharing, expanded before every simulation.
    LocomotionProblem(Organism organism, CpgKind kind, EvaluationSettings settings, SimConfig config,
                      FailureTraining training, bool mirrorSharing = false);

    const Organism &organism() const { return m_organism; }
    CpgKind kind() const { return m_kind; }
    const EvaluationSettings &settings() const { return m_settings; }
    const SimConfig &config() const { return m_config; }
    const FailureTraining &training() const { return m_training; }
    const Bounds &bounds() const { return m_bounds; } // of the candidates the optimizer sees
    // Trains across physics: every candidate then runs under each of the
    // ranges' k physics, drawn here from `seed` on top of config(), and its
    // fitness per scenario combines them (mean or worst). Without this call
    // every candidate runs under config() alone, as before ranges existed.
    void spreadOver(const PhysicsRanges &ranges, std::uint64_t seed);
    const std::optional<PhysicsRanges> &ranges() const { return m_ranges; }
    const std::vector<SimConfig> &drawnPhysics() const { return m_physics; } // empty without ranges
    // Physics each candidate runs under per scenario: k with ranges, else 1.
    std::size_t physicsCount() const { return m_physics.empty() ? 1 : m_physics.size(); }
    const std::optional<MirrorSharing> &sharing() const { return m_sharing; }
    // The per-module CPG parameters of a candidate (itself without sharing).
    Eigen::VectorXd cpgParameters(const Eigen::VectorXd &candidate) const;

    // Aggregated fitness of every candidate over `scenarios`; one simulation
    // (one true evaluation) per candidate, scenario and drawn physics, spread over the
    // evaluator's threads. Order and values do not depend on the thread count.
    std::vector<double> evaluate(const std::vector<Eigen::VectorXd> &candidates,
                                 const std::vector<FailureScenario> &scenarios, Evaluator &evaluator) const;

    // Each candidate's fitness under each scenario, [candidate][scenario]
    // (with ranges: combined over the drawn physics).
    std::vector<std::vector<double>> evaluateEach(const std::vector<Eigen::VectorXd> &candidates,
                                                  const std::vector<FailureScenario> &scenarios,
                                                  Evaluator &evaluator) const;

    // The simulations numbered `jobs` of a batch, in that order (job j is
    // candidate j / (S·P) under scenario (j / P) % S and drawn physics j % P,
    // P = physicsCount()): one process's share of a batch a BatchSpreader splits.
    std::vector<double> evaluateJobs(const std::vector<Eigen::VectorXd> &candidates,
                                     const std::vector<FailureScenario> &scenarios, const std::vector<std::size_t> &jobs,
                                     Evaluator &evaluator) const;

private:
    Organism m_organism;
    CpgKind m_kind;
    EvaluationSettings m_settings;
    SimConfig m_config;
    FailureTraining m_training;
    std::optional<PhysicsRanges> m_ranges;
    std::vector<SimConfig> m_physics;        // the drawn physics; empty without ranges
    std::optional<MirrorSharing> m_sharing;
    Bounds m_bounds;
};

} // namespace loco
