// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "optimizer.h"
#include "random.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace loco {

struct CmaesSettings
{
    int lambda = 0;        // offspring per generation; 0 → 4 + floor(3 ln n)
    double sigma0 = 0.3;   // initial step size as a fraction of each parameter's box range
    Eigen::VectorXd start; // initial mean; empty → box centre (clamped into the box otherwise)
    // The start's fitness when it is already known (a structured start that
    // was evaluated). Then the search first finds its step size at the
    // start: while no sample of a generation reaches this fitness, the mean
    // stays at the start and σ halves, at most kMaxStartHalvings times; the
    // usual update takes over from the first generation that reaches it.
    // Unset: the usual CMA-ES from the first generation.
    std::optional<double> startFitness;
};

// Halvings of σ at a start of known fitness (σ₀ / 64 at the most): a start
// that no nearby sample reaches is left to the usual update after that.
inline constexpr int kMaxStartHalvings = 6;

// (μ/μ_w, λ) CMA-ES with the default parameters of Hansen, "The CMA
// Evolution Strategy: A Tutorial" (2016): positive recombination weights
// only, cumulative step-size adaptation, rank-one and rank-μ covariance
// update with the h_σ stall, lazy eigendecomposition.
//
// It searches in normalized coordinates (the box mapped to [0,1]^n), so
// one σ fits parameters of any range. Box bounds follow Hansen et al.
// 2009 (IEEE TEC 13(1), as in pycma's BoundPenalty): ask() returns each
// sample clamped into the box, the ranking adds the penalty
// Σ γ_i (x_i − clamp(x_i))² / n, and the update uses the unclamped
// sample, so the distribution is not distorted by the repair. The weights
// γ_i start from the fitness interquartile range once the mean leaves the
// box and grow while it stays far outside.
class Cmaes final : public Optimizer
{
public:
    // An empty or inverted box, lambda of 1 or negative, sigma0 <= 0, or a
    // start of the wrong size break its contract (contract.h).
    Cmaes(Bounds bounds, CmaesSettings settings, std::uint64_t seed);

    std::string_view method() const override { return "cmaes"; }
    std::vector<Eigen::VectorXd> ask() override;
    void tell(std::span<const double> fitness) override;
    OptimizerStats stats() const override;
    std::string settingsText() const override;
    QJsonObject saveState() const override;
    Result<void> restoreState(const QJsonObject &state) override;

    int lambda() const { return m_lambda; }
    int mu() const { return m_mu; }
    double sigma() const { return m_s.sigma; } // in normalized coordinates

private:
    struct State
    {
        Eigen::VectorXd mean;           // normalized
        double sigma = 0;
        Eigen::MatrixXd C;
        Eigen::MatrixXd B;              // eigenvectors of C
        Eigen::VectorXd D;              // square roots of C's eigenvalues
        Eigen::VectorXd pathSigma;
        Eigen::VectorXd pathC;
        long long evaluations = 0;      // samples told (drives h_σ and the eigen schedule)
        long long eigenAt = 0;          // evaluations at the last decomposition
        int generation = 0;
        // Step search at a start of known fitness (CmaesSettings::startFitness).
        bool searchingStep = false;
        int stepHalvings = 0;
        std::vector<Eigen::VectorXd> pending; // normalized steps y = B D z of the asked generation
        // Boundary penalty (Hansen et al. 2009).
        Eigen::VectorXd gamma;
        bool gammaSet = false;
        std::vector<double> spreadHistory; // normalized fitness IQRs, newest first
        // Progress.
        bool hasBest = false;
        double bestFitness = 0;
        Eigen::VectorXd best;
        double meanFitness = 0;
        double stdFitness = 0;
    };

    Eigen::VectorXd toBox(const Eigen::VectorXd &normalized) const;
    void updateBoundaryWeights(const std::vector<double> &objective);
    bool halveAtStart(std::span<const double> fitness);
    void decompose();
    // restoreState's steps: each returns what was wrong, or "".
    std::string restoreDistribution(const QJsonObject &o, State &s) const;
    std::string restoreCounters(const QJsonObject &o, State &s) const;
    std::string restoreSamples(const QJsonObject &o, State &s) const;
    std::string restoreStatistics(const QJsonObject &o, State &s) const;
    std::string restoreStepSearch(const QJsonObject &o, State &s) const;

    Bounds m_bounds;
    Eigen::VectorXd m_scale;   // box range per parameter (1 for a zero-width one)
    int m_n = 0;
    int m_lambda = 0;
    int m_mu = 0;
    double m_sigma0 = 0;
    bool m_startGiven = false;
    std::optional<double> m_startFitness;
    // Strategy parameters, fixed by n and λ.
    Eigen::VectorXd m_weights;
    double m_muEff = 0;
    double m_cSigma = 0, m_dSigma = 0, m_cc = 0, m_c1 = 0, m_cMu = 0;
    double m_chiN = 0;         // E||N(0, I)||

    State m_s;
    Random m_random;
};

} // namespace loco
