// SPDX-License-Identifier: GPL-3.0-or-later
#include "locomotionproblem.h"

#include "contract.h"
#include "batchspreader.h"
#include "cpg/cpg.h"

#include <numeric>

namespace loco {

LocomotionProblem::LocomotionProblem(Organism organism, CpgKind kind, EvaluationSettings settings, SimConfig config,
                                     FailureTraining training, bool mirrorSharing)
    : m_organism(std::move(organism)), m_kind(kind), m_settings(settings), m_config(config),
      m_training(std::move(training))
{
    if (mirrorSharing) {
        if (m_kind != CpgKind::Sine)
            contractViolation("mirror sharing is for the sine CPG only");
        m_sharing = MirrorSharing::forOrganism(m_organism);
        if (!m_sharing)
            contractViolation("robot '" + m_organism.name() + "' has no modules that mirror each other");
        m_bounds = m_sharing->reducedBounds();
        return;
    }
    const auto specs = cpgParameterSpecs(m_kind, m_organism.moduleCount());
    m_bounds.lower.resize(static_cast<Eigen::Index>(specs.size()));
    m_bounds.upper.resize(static_cast<Eigen::Index>(specs.size()));
    for (std::size_t i = 0; i < specs.size(); ++i) {
        m_bounds.lower[static_cast<Eigen::Index>(i)] = specs[i].lower;
        m_bounds.upper[static_cast<Eigen::Index>(i)] = specs[i].upper;
    }
}

void LocomotionProblem::spreadOver(const PhysicsRanges &ranges, std::uint64_t seed)
{
    m_ranges = ranges;
    m_physics = ranges.draw(m_config, seed);
}

std::vector<double> LocomotionProblem::evaluateJobs(const std::vector<Eigen::VectorXd> &candidates,
                                                    const std::vector<FailureScenario> &scenarios,
                                                    const std::vector<std::size_t> &jobs, Evaluator &evaluator) const
{
    const std::size_t physics = physicsCount();
    const std::size_t perCandidate = scenarios.size() * physics;
    // One simulator per scenario and physics, shared read-only by the jobs.
    std::vector<Simulator> simulators;
    simulators.reserve(perCandidate);
    for (const FailureScenario &s : scenarios) {
        if (m_physics.empty())
            simulators.emplace_back(m_organism, m_config, s);
        for (const SimConfig &config : m_physics)
            simulators.emplace_back(m_organism, config, s);
    }
    std::vector<double> fitness(jobs.size());
    evaluator.run(jobs.size(), [&](std::size_t k) {
        const std::size_t c = jobs[k] / perCandidate, s = jobs[k] % perCandidate;
        const Eigen::VectorXd x = cpgParameters(candidates[c]);
        fitness[k] = loco::evaluate(simulators[s], m_kind, std::span<const double>(x.data(), static_cast<std::size_t>(x.size())),
                                    m_settings)
                         .fitness;
    });
    return fitness;
}

Eigen::VectorXd LocomotionProblem::cpgParameters(const Eigen::VectorXd &candidate) const
{
    return m_sharing ? m_sharing->expand(candidate) : candidate;
}

std::vector<std::vector<double>> LocomotionProblem::evaluateEach(const std::vector<Eigen::VectorXd> &candidates,
                                                                 const std::vector<FailureScenario> &scenarios,
                                                                 Evaluator &evaluator) const
{
    const std::size_t physics = physicsCount();
    const std::size_t perCandidate = scenarios.size() * physics;
    std::vector<double> flat;
    if (BatchSpreader *spreader = evaluator.spreader()) {
        flat = spreader->spread(*this, candidates, scenarios, evaluator);
    } else {
        std::vector<std::size_t> all(candidates.size() * perCandidate);
        std::iota(all.begin(), all.end(), std::size_t{0});
        flat = evaluateJobs(candidates, scenarios, all, evaluator);
    }
    std::vector<std::vector<double>> result(candidates.size());
    if (!m_ranges) {
        for (std::size_t c = 0; c < candidates.size(); ++c)
            result[c].assign(flat.begin() + static_cast<std::ptrdiff_t>(c * perCandidate),
                             flat.begin() + static_cast<std::ptrdiff_t>((c + 1) * perCandidate));
        return result;
    }
    // Physics first: a scenario's fitness is its mean or worst over the
    // drawn physics, and the failure aggregate then combines scenarios.
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        for (std::size_t s = 0; s < scenarios.size(); ++s) {
            const auto first = flat.begin() + static_cast<std::ptrdiff_t>(c * perCandidate + s * physics);
            result[c].push_back(m_ranges->combine(std::vector<double>(first, first + static_cast<std::ptrdiff_t>(physics))));
        }
    }
    return result;
}

std::vector<double> LocomotionProblem::evaluate(const std::vector<Eigen::VectorXd> &candidates,
                                                const std::vector<FailureScenario> &scenarios,
                                                Evaluator &evaluator) const
{
    std::vector<double> fitness;
    for (const std::vector<double> &each : evaluateEach(candidates, scenarios, evaluator))
        fitness.push_back(aggregateFitness(m_training.aggregate, each));
    return fitness;
}

} // namespace loco
