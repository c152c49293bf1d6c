// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geneticalgorithm.h"
#include "optimizer.h"
#include "particleswarm.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace loco {

struct HybridSettings
{
    int psoRuns = 5;         // short, independent PSO runs first ...
    int psoIterations = 20;  // ... of this many iterations each
    PsoSettings pso;
    GaSettings ga;           // then a GA seeded with the best points they found
};

// The thesis's future work (5.1): "swarms of particles obtained from several
// short PSO runs as an initial population of GA". PSO finds good regions
// fast; the GA then refines them with its more stable convergence. The GA's
// initial population is the best distinct points the PSO runs evaluated
// (they keep their true fitness, so seeding costs nothing).
class HybridOptimizer final : public Optimizer
{
public:
    HybridOptimizer(Bounds bounds, HybridSettings settings, std::uint64_t seed);

    std::string_view method() const override { return "hybrid"; }
    std::vector<Eigen::VectorXd> ask() override;
    void tell(std::span<const double> fitness) override;
    OptimizerStats stats() const override;
    std::string settingsText() const override;
    QJsonObject saveState() const override;
    Result<void> restoreState(const QJsonObject &state) override;

    bool inGaPhase() const { return m_ga != nullptr; }

private:
    std::unique_ptr<ParticleSwarm> makeSwarm(int run) const;
    void startGa();
    void archive(const std::vector<Eigen::VectorXd> &points, std::span<const double> fitness);

    Bounds m_bounds;
    HybridSettings m_settings;
    std::uint64_t m_seed;
    int m_run = 0;                       // PSO run in progress
    int m_iteration = 0;                 // tell() calls overall
    std::unique_ptr<ParticleSwarm> m_swarm;
    std::unique_ptr<GeneticAlgorithm> m_ga;
    std::vector<Eigen::VectorXd> m_pending;   // last ask() of the PSO phase
    std::vector<Eigen::VectorXd> m_archive;   // best points of the PSO phase ...
    std::vector<double> m_archiveFitness;     // ... and their true fitness, best first
    OptimizerStats m_psoBest;                 // best over all PSO runs
};

} // namespace loco
