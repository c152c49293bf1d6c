// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "optimizer.h"
#include "random.h"

#include <Eigen/Core>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace loco {

// Thesis 4.2.1 defaults; σ_η² = sigmaEta2Factor / n (Eq. 3.8).
struct GaSettings
{
    int population = 150;
    double keepFraction = 0.4;          // 1 − generation gap
    double mutationRate = 0.05;         // per gene (Alg. 5)
    double sigmaXi2 = 0.25;
    double sigmaEta2Factor = 0.35 * 0.35;
    bool fitnessEstimation = false;     // FE-GA (thesis 3.2.3, Alg. 6)
    double rMin = 0.7;
    double trueEvaluationFloor = 0.6;   // P'_E
};

// Real-coded GA with UNDX crossover (thesis 3.2.2), optionally with fitness
// estimation. Each generation keeps the best keepFraction of the population
// (with their fitness and reliability, not re-evaluated) and fills the rest
// with children of the kept individuals: x1, x2 by roulette, x3 uniformly at
// random (see geneticalgorithm.cpp), clamped to the box, then mutated.
// Estimated fitness takes part in selection like a true one; stats() reports
// the best TRUE fitness only.
class GeneticAlgorithm final : public Optimizer
{
public:
    // An empty or inverted box or settings out of range (population < 3, no
    // kept or no new individuals, ...) break its contract (contract.h).
    GeneticAlgorithm(Bounds bounds, GaSettings settings, std::uint64_t seed);

    std::string_view method() const override;
    // The whole random population first, then each generation's children that
    // need a true fitness (with estimation possibly none: an empty batch, then
    // tell({}) completes the generation). Asking again before tell() returns
    // the same batch.
    std::vector<Eigen::VectorXd> ask() override;
    // A wrong count, a non-finite value or no pending ask() break its contract.
    void tell(std::span<const double> fitness) override;
    OptimizerStats stats() const override;

    std::string settingsText() const override;
    QJsonObject saveState() const override;
    // Needs the same method, dimension and bounds; adopts the saved settings
    // (they belong to the run) and everything else, random generator included.
    Result<void> restoreState(const QJsonObject &state) override;

    // Starts from known individuals instead of a random population (the
    // hybrid method's PSO results): they keep their true fitness, and the
    // first ask() already returns children. Needs at least keptCount()
    // points, before the first ask() (its contract).
    void seedPopulation(const std::vector<Eigen::VectorXd> &points, const std::vector<double> &fitness);

    const GaSettings &settings() const { return m_settings; }
    int keptCount() const { return m_keep; }
    long long trueEvaluations() const { return m_trueEvaluations; }

    struct Individual
    {
        Eigen::VectorXd x;
        double fitness = 0;
        double reliability = 1; // 1 for a true fitness, < 1 (mostly) for an estimate
    };
    // The current population, best first (after the first tell()).
    const std::vector<Individual> &population() const { return m_population; }

private:
    void makeChildren();
    // restoreState's steps, in order: each says what was wrong.
    Result<void> restoreSettings(const QJsonObject &state);
    Result<void> restoreCounters(const QJsonObject &state);
    Result<void> restoreIndividuals(const QJsonObject &state);
    Result<void> restoreBest(const QJsonObject &state);

    Bounds m_bounds;
    GaSettings m_settings;
    int m_keep = 0;
    Random m_random;

    std::vector<Individual> m_population; // sorted, best first
    // The next generation's new individuals and which of them ask() handed
    // out (indices, increasing); valid while m_pending.
    std::vector<Individual> m_children;
    std::vector<int> m_asked;
    bool m_pending = false;
    bool m_seeded = false;  // started from seedPopulation()

    int m_iteration = 0;
    long long m_trueEvaluations = 0;
    long long m_estimatedEvaluations = 0;
    double m_bestFitness = 0;   // best true fitness, valid once m_best is non-empty
    Eigen::VectorXd m_best;
};

// Alg. 4's wheel: cumulative selection weights. Fitness may be negative, so
// w_i = f_i − min(f_min, 0) + 0.1·(f_max − f_min): plain fitness-proportional
// (plus a small floor) when all fitness is positive, shifted otherwise, and
// the worst individual keeps a weight > 0. All equal → all weights equal.
std::vector<double> rouletteWheel(std::span<const double> fitness);
// One spin: index i with probability w_i / Σw. Draws one random number.
int spinRoulette(std::span<const double> wheel, Random &random);
// Alg. 5: each gene with probability rate becomes uniform in its range.
void mutate(Eigen::VectorXd &x, const Bounds &bounds, double rate, Random &random);

} // namespace loco
