// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "fitnessestimation.h"
#include "optimizer.h"
#include "random.h"

#include <Eigen/Core>
#include <QJsonObject>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// Thesis 3.2.1 defaults (c1 = c2 = 2, ω = 1, p_c = 0.25, t_keep = 10) and
// 3.2.3 / 4.x for fitness estimation (r_min, P'_E = 0.6).
struct PsoSettings
{
    int particles = 20;
    double c1 = 2, c2 = 2, inertia = 1;
    double vmax = 0.2;                  // fraction of each dimension's range
    double pc = 0.25;                   // probability that a particle is in another's neighbourhood
    int tkeep = 10;                     // iterations a neighbourhood structure is kept
    bool fitnessEstimation = false;     // FE-PSO (Alg. 6)
    double rMin = 0.8;                  // estimates less reliable than this are evaluated truly
    double trueEvaluationFloor = 0.6;   // P'_E: share of positions evaluated truly regardless
};

// Particle swarm optimization (thesis Alg. 2 with Alg. 3 neighbourhoods),
// optionally with fitness estimation (FE-PSO, Alg. 6 with Eqs. 3.13/3.14),
// in ask/tell form.
//
// One iteration is one pass of Alg. 2's loop over the particles. Because G
// is evaluated at a particle's current position before anything else in its
// loop body, and evaluation draws no random numbers, all current positions
// can be evaluated first (ask/tell) and the loop body then run for i = 0..P-1
// in order; the result is identical to the sequential algorithm. gbest_i is
// the best pbest among i and its neighbours as updated so far in the pass,
// exactly what the sequential loop sees.
//
// Decisions where the thesis leaves room:
// - Alg. 2 moves first, then updates the velocity with the NEW position:
//   x := x + v; v := ω v + c1 r1 (pbest − x) + c2 r2 (gbest − x). We follow
//   it literally. r1 and r2 are one scalar rnd(0,1) each per particle and
//   iteration (as written in Alg. 2), drawn r1 then r2.
// - gbest_i is recomputed every pass from i's current neighbourhood (i
//   included). Alg. 2 as printed keeps gbest_i from pass to pass and its
//   inner test reads G(pbest_i), evidently meaning pbest_j; since pbests
//   never get worse the two readings differ only after a re-structuring,
//   where ours forgets the old neighbours, as Alg. 3 intends.
// - Bounds: a move that leaves the box is clamped to the box face and that
//   velocity component is set to zero (before the velocity update), so the
//   particle does not keep pushing outward; the attraction terms then pull
//   it back in. Positions therefore never leave the box.
// - Neighbourhoods: every particle independently contains every other one
//   with probability p_c (asymmetric); built at construction and rebuilt
//   before iterations t_keep, 2 t_keep, ...
// - FE-PSO: the parents of x^{k+1} are x^k, x^{k-1}, pbest^k and gbest^k
//   (the ones used in the velocity update) with their rated fitness; after
//   the first iteration x^{k-1} does not exist, so only the other three are
//   used. Estimated values take part in pbest/gbest comparisons like true
//   ones (as in the thesis), but stats().bestFitness/best report the best
//   TRUE fitness told so far.
// - stats(): meanFitness/stdFitness (population std) are over the swarm's
//   values in the iteration just told, true and estimated; bestFitness is
//   −inf and best empty before the first tell(); estimatedEvaluations counts
//   the estimates of completed iterations, so after N tells simulated plus
//   estimated positions are N · particles.
// - An FE-PSO iteration may need no true evaluation at all; ask() is then
//   empty and tell({}) advances the swarm.
// - Fitness must be finite (checkpoints are JSON); tell() aborts otherwise.
class ParticleSwarm final : public Optimizer
{
public:
    // Inconsistent bounds or settings break its contract (contract.h); the
    // request checks what a user gives.
    ParticleSwarm(Bounds bounds, PsoSettings settings, std::uint64_t seed);

    std::string_view method() const override;
    // The positions needing a true fitness, in particle order; the same
    // batch until tell().
    std::vector<Eigen::VectorXd> ask() override;
    // Fitness of ask()'s batch, same order (a wrong count or a non-finite
    // value breaks the contract). Then runs one pass of Alg. 2.
    void tell(std::span<const double> fitness) override;
    OptimizerStats stats() const override;
    std::string settingsText() const override;
    QJsonObject saveState() const override;
    Result<void> restoreState(const QJsonObject &state) override;

    const PsoSettings &settings() const { return m_settings; }
    // Indices of particle i's neighbours (not including i), for tests and
    // diagnostics.
    const std::vector<int> &neighbourhood(int particle) const { return m_neighbours.at(std::size_t(particle)); }
    // Particle indices of the current ask() batch.
    const std::vector<int> &pendingParticles() const { return m_pending; }

private:
    void generateNeighbourhoods();
    void runPass();
    // restoreState's steps: each returns the field it failed on, or null.
    const char *restoreCounters(const QJsonObject &state);
    const char *restoreSwarm(const QJsonObject &state);
    const char *restoreNeighbourhoods(const QJsonObject &state);
    const char *restoreStatistics(const QJsonObject &state);

    Bounds m_bounds;
    PsoSettings m_settings;
    Eigen::VectorXd m_vmax;
    Random m_random;

    std::vector<Eigen::VectorXd> m_x;          // current positions x^k
    std::vector<Eigen::VectorXd> m_v;
    std::vector<RatedFitness> m_xFitness;      // valid once told or estimated
    std::vector<Eigen::VectorXd> m_previous;   // x^{k-1}, valid when m_hasPrevious
    std::vector<RatedFitness> m_previousFitness;
    bool m_hasPrevious = false;
    std::vector<Eigen::VectorXd> m_pbest;
    std::vector<RatedFitness> m_pbestFitness;
    std::vector<Eigen::VectorXd> m_gbest;      // kept for FE-PSO's parents
    std::vector<RatedFitness> m_gbestFitness;
    std::vector<std::vector<int>> m_neighbours;
    std::vector<int> m_pending;

    int m_iteration = 0;
    long long m_estimated = 0;       // in completed iterations
    int m_estimatedPending = 0;      // estimated positions of the iteration being asked
    bool m_hasBest = false;
    double m_bestFitness = 0;
    Eigen::VectorXd m_best;
    double m_meanFitness = 0;
    double m_stdFitness = 0;
};

} // namespace loco
