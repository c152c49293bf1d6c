// SPDX-License-Identifier: GPL-3.0-or-later
// GeneticAlgorithm: the generation cycle (costs, elitism, bounds), roulette
// and mutation statistics, convergence on test functions, FE-GA, determinism
// and checkpoints.
#include "../support/resultsupport.h"
#include "optim/geneticalgorithm.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <numbers>
#include <set>

using namespace loco;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;
using loco::testsupport::succeeded;

namespace {

using Function = std::function<double(const Eigen::VectorXd &)>;

Bounds box(int n, double lo, double hi)
{
    return {Eigen::VectorXd::Constant(n, lo), Eigen::VectorXd::Constant(n, hi)};
}

double sphere(const Eigen::VectorXd &x)
{
    return -x.squaredNorm();
}

double rastrigin(const Eigen::VectorXd &x)
{
    double sum = 10.0 * double(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i)
        sum += x[i] * x[i] - 10.0 * std::cos(2 * std::numbers::pi * x[i]);
    return -sum;
}

std::vector<double> evaluate(const std::vector<Eigen::VectorXd> &batch, const Function &f)
{
    std::vector<double> fitness;
    for (const Eigen::VectorXd &x : batch)
        fitness.push_back(f(x));
    return fitness;
}

// One generation; returns how many candidates were asked.
std::size_t step(GeneticAlgorithm &ga, const Function &f)
{
    const std::vector<Eigen::VectorXd> batch = ga.ask();
    ga.tell(evaluate(batch, f));
    return batch.size();
}

void run(GeneticAlgorithm &ga, const Function &f, int generations)
{
    for (int g = 0; g < generations; ++g)
        step(ga, f);
}

GaSettings fe()
{
    GaSettings s;
    s.fitnessEstimation = true;
    return s;
}

} // namespace

TEST(GeneticAlgorithm, RejectsBadSetup)
{
    EXPECT_DEATH(GeneticAlgorithm(box(0, 0, 1), {}, 1), "broken precondition: .*one lower and one upper value");
    EXPECT_DEATH(GeneticAlgorithm(box(3, 1, 1), {}, 1), "broken precondition: .*below its upper bound");
    GaSettings s;
    s.population = 2;
    EXPECT_DEATH(GeneticAlgorithm(box(3, 0, 1), s, 1), "broken precondition: .*population must be at least 3");
    s = {};
    s.keepFraction = 1.0;
    EXPECT_DEATH(GeneticAlgorithm(box(3, 0, 1), s, 1), "broken precondition: .*keepFraction must be in");
    s = {};
    s.mutationRate = -0.1;
    EXPECT_DEATH(GeneticAlgorithm(box(3, 0, 1), s, 1), "broken precondition: .*mutationRate must be in");
    EXPECT_NO_THROW(GeneticAlgorithm(box(3, 0, 1), {}, 1));
}

TEST(GeneticAlgorithm, MethodAndSettingsText)
{
    GeneticAlgorithm ga(box(4, 0, 1), {}, 1), fega(box(4, 0, 1), fe(), 1);
    EXPECT_EQ(ga.method(), "ga");
    EXPECT_EQ(fega.method(), "fe-ga");
    EXPECT_EQ(ga.keptCount(), 60);
    EXPECT_EQ(ga.settingsText(), "population=150 keepFraction=0.4 mutationRate=0.05 sigmaXi2=0.25 "
                                 "sigmaEta2Factor=0.12249999999999998 fitnessEstimation=false rMin=0.7 "
                                 "trueEvaluationFloor=0.6");
    EXPECT_NE(fega.settingsText().find("fitnessEstimation=true"), std::string::npos);
    EXPECT_EQ(fega.settingsText().find('\n'), std::string::npos);
}

TEST(GeneticAlgorithm, FirstAskIsTheWholeRandomPopulation)
{
    const Bounds b{Eigen::Vector3d(-1, 0, 10), Eigen::Vector3d(1, 0.5, 20)};
    GeneticAlgorithm ga(b, {}, 3);
    const auto batch = ga.ask();
    ASSERT_EQ(batch.size(), 150u);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(3);
    for (const auto &x : batch) {
        EXPECT_TRUE((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all());
        mean += x / 150.0;
    }
    // Uniform: the mean is near the centre (5 standard errors of range/√12/√150).
    const Eigen::VectorXd centre = 0.5 * (b.lower + b.upper);
    for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(mean[j], centre[j], 5 * b.range()[j] / std::sqrt(12.0 * 150));
    EXPECT_EQ(ga.ask(), batch); // same batch until told
    EXPECT_EQ(ga.stats().iteration, 0);
}

TEST(GeneticAlgorithm, GenerationCostsNinetyTrueEvaluations)
{
    GeneticAlgorithm ga(box(10, -5, 5), {}, 4);
    EXPECT_EQ(step(ga, sphere), 150u);
    for (int g = 1; g <= 20; ++g) {
        EXPECT_EQ(step(ga, sphere), 90u);
        EXPECT_EQ(ga.trueEvaluations(), 150 + 90 * g);
        EXPECT_EQ(ga.stats().iteration, g + 1);
        EXPECT_EQ(ga.stats().estimatedEvaluations, 0);
        EXPECT_EQ(ga.population().size(), 150u);
    }
}

TEST(GeneticAlgorithm, KeptIndividualsAreNotReasked)
{
    GeneticAlgorithm ga(box(10, -5, 5), {}, 5);
    run(ga, sphere, 3);
    for (int g = 0; g < 5; ++g) {
        const std::vector<GeneticAlgorithm::Individual> before = ga.population();
        const auto batch = ga.ask();
        for (const auto &x : batch)
            for (int i = 0; i < ga.keptCount(); ++i)
                ASSERT_NE(x, before[std::size_t(i)].x);
        ga.tell(evaluate(batch, sphere));
        // All 60 survive with their fitness (children can only push them down).
        for (int i = 0; i < ga.keptCount(); ++i) {
            const auto &kept = before[std::size_t(i)];
            int found = 0;
            for (const auto &now : ga.population())
                found += now.x == kept.x && now.fitness == kept.fitness && now.reliability == 1.0;
            EXPECT_GE(found, 1);
        }
        // Sorted, best first.
        for (std::size_t i = 1; i < ga.population().size(); ++i)
            EXPECT_GE(ga.population()[i - 1].fitness, ga.population()[i].fitness);
    }
}

TEST(GeneticAlgorithm, AllCandidatesStayInTheBox)
{
    // The optimum is the upper corner, so UNDX keeps throwing children out of
    // the box and the clamp must bring them back.
    const Bounds b = box(6, -1, 2);
    const Function corner = [](const Eigen::VectorXd &x) { return x.sum(); };
    GeneticAlgorithm ga(b, {}, 6);
    int onBoundary = 0;
    for (int g = 0; g < 40; ++g) {
        const auto batch = ga.ask();
        for (const auto &x : batch) {
            ASSERT_TRUE(x.allFinite());
            ASSERT_TRUE((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all());
            onBoundary += (x.array() == b.upper.array()).any();
        }
        ga.tell(evaluate(batch, corner));
    }
    EXPECT_GT(onBoundary, 0);
    EXPECT_GT(ga.stats().bestFitness, 11.5); // max 12
}

TEST(GeneticAlgorithm, TellChecksItsInput)
{
    GeneticAlgorithm ga(box(3, 0, 1), {}, 7);
    EXPECT_DEATH(ga.tell(std::vector<double>{}), "broken precondition: .*without a pending ask");
    const auto batch = ga.ask();
    const QJsonObject before = ga.saveState();
    EXPECT_DEATH(ga.tell(std::vector<double>(149, 0.0)), "broken precondition: .*fitness values for");
    std::vector<double> bad(150, 0.0);
    bad[3] = std::nan("");
    EXPECT_DEATH(ga.tell(bad), "broken precondition: .*non-finite fitness");
    EXPECT_EQ(ga.saveState(), before);
    EXPECT_EQ(ga.ask(), batch);
    ga.tell(std::vector<double>(150, 1.0));
    EXPECT_EQ(ga.stats().iteration, 1);
}

TEST(Roulette, NegativeFitnessFavoursTheBetter)
{
    const std::vector<double> fitness{-50, -40, -30, -20, -10, -1};
    const std::vector<double> wheel = rouletteWheel(fitness);
    // w_i = f_i − f_min + 0.1 (f_max − f_min): the documented formula.
    const double range = 49;
    std::vector<double> p;
    for (double f : fitness)
        p.push_back(f + 50 + 0.1 * range);
    const double sum = wheel.back() * 50; // wheel is scaled by 1/max|f| = 1/50
    EXPECT_NEAR(sum, std::accumulate(p.begin(), p.end(), 0.0), 1e-9);
    Random random(21);
    const int spins = 100000;
    std::vector<int> count(fitness.size());
    for (int k = 0; k < spins; ++k)
        ++count[std::size_t(spinRoulette(wheel, random))];
    for (std::size_t i = 0; i < fitness.size(); ++i) {
        const double q = p[i] / sum;
        EXPECT_NEAR(count[i] / double(spins), q, 5 * std::sqrt(q * (1 - q) / spins)) << i;
        if (i > 0) {
            EXPECT_GT(count[i], count[i - 1]);
        }
    }
    EXPECT_GT(count[0], 0); // the worst still gets a chance
}

TEST(Roulette, SelectionIsTheSameOnAnyFitnessScale)
{
    // Fitness in module lengths is ten times fitness in metres for the same
    // motion (docs/simulation.md, "Fitness units"): the slots' shares must not move.
    const std::vector<double> metres{0.21, -0.05, 0.35, 0.02, -0.3, 0.11};
    std::vector<double> moduleLengths;
    for (double f : metres)
        moduleLengths.push_back(10 * f);
    const std::vector<double> a = rouletteWheel(metres), b = rouletteWheel(moduleLengths);
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(a[i] / a.back(), b[i] / b.back(), 1e-15) << i;
}

TEST(Roulette, DegenerateWheels)
{
    for (const std::vector<double> &fitness :
         {std::vector<double>{-3, -3, -3, -3}, {0, 0, 0, 0}, {5, 5, 5, 5}, {-1e308, 1e308, 0, 1}, {1e-300, 2e-300, 0, 0}}) {
        const std::vector<double> wheel = rouletteWheel(fitness);
        for (std::size_t i = 0; i < wheel.size(); ++i) {
            ASSERT_TRUE(std::isfinite(wheel[i]));
            ASSERT_GT(wheel[i], i > 0 ? wheel[i - 1] : 0.0); // every slot has weight
        }
        Random random(22);
        for (int k = 0; k < 1000; ++k) {
            const int i = spinRoulette(wheel, random);
            ASSERT_TRUE(i >= 0 && i < 4);
        }
    }
    // Equal fitness: uniform.
    const std::vector<double> wheel = rouletteWheel(std::vector<double>{-7, -7, -7, -7});
    Random random(23);
    std::vector<int> count(4);
    for (int k = 0; k < 40000; ++k)
        ++count[std::size_t(spinRoulette(wheel, random))];
    for (int c : count)
        EXPECT_NEAR(c / 40000.0, 0.25, 5 * std::sqrt(0.25 * 0.75 / 40000));
}

TEST(Mutation, RatePerGeneAndUniformValues)
{
    const Bounds b = box(10, -2, 6);
    Random random(31);
    const int vectors = 20000, genes = vectors * 10;
    int mutated = 0;
    double sum = 0;
    for (int k = 0; k < vectors; ++k) {
        Eigen::VectorXd x = Eigen::VectorXd::Constant(10, 100.0); // outside: a mutation is visible
        mutate(x, b, 0.05, random);
        for (int j = 0; j < 10; ++j)
            if (x[j] != 100.0) {
                ++mutated;
                sum += x[j];
                ASSERT_TRUE(x[j] >= -2 && x[j] < 6);
            }
    }
    EXPECT_NEAR(mutated / double(genes), 0.05, 5 * std::sqrt(0.05 * 0.95 / genes));
    EXPECT_NEAR(sum / mutated, 2.0, 5 * 8 / std::sqrt(12.0 * mutated));
}

TEST(Mutation, GeneticAlgorithmMutatesFivePercentOfChildGenes)
{
    // Zero UNDX variances make each child exactly the midpoint of x1 and x2,
    // so its mutated genes are the ones no pair of the pool explains.
    GaSettings s;
    s.sigmaXi2 = 0;
    s.sigmaEta2Factor = 0;
    GeneticAlgorithm ga(box(10, 0, 1), s, 32);
    const Function flat = [](const Eigen::VectorXd &) { return 0.0; };
    run(ga, flat, 1);
    int mutated = 0, genes = 0;
    for (int g = 0; g < 20; ++g) {
        const std::vector<GeneticAlgorithm::Individual> pool(ga.population().begin(),
                                                             ga.population().begin() + ga.keptCount());
        const auto batch = ga.ask();
        for (const auto &child : batch) {
            int explained = 0;
            for (std::size_t a = 0; a < pool.size(); ++a)
                for (std::size_t c = a + 1; c < pool.size(); ++c) {
                    int same = 0;
                    for (int j = 0; j < 10; ++j)
                        same += child[j] == 0.5 * (pool[a].x[j] + pool[c].x[j]);
                    explained = std::max(explained, same);
                }
            mutated += 10 - explained;
            genes += 10;
        }
        ga.tell(evaluate(batch, flat));
    }
    EXPECT_NEAR(mutated / double(genes), 0.05, 5 * std::sqrt(0.05 * 0.95 / genes));
}

// Thresholds: about 4× the worst best fitness measured over seeds 1–10
// (sphere after 100 generations: −6e-5 … −2.6e-3; Rastrigin after 200:
// −2e-5 … −1.7e-3; Rosenbrock after 100: −6.3 … −8.5).
TEST(GeneticAlgorithm, MaximizesSphere)
{
    // −|x|² in [−5, 5]^10; the best of the random population is about −30.
    for (std::uint64_t seed : {1, 2, 3}) {
        GeneticAlgorithm ga(box(10, -5, 5), {}, seed);
        run(ga, sphere, 1);
        const double initial = ga.stats().bestFitness;
        run(ga, sphere, 100); // 9150 evaluations
        const OptimizerStats s = ga.stats();
        EXPECT_GT(s.bestFitness, -0.01) << "seed " << seed << " initial " << initial;
        EXPECT_EQ(s.bestFitness, sphere(s.best));
        EXPECT_LT(s.best.norm(), 0.1);
    }
}

TEST(GeneticAlgorithm, OptimizesRastrigin)
{
    // 10-D Rastrigin, maximum 0, local maxima about −1 apart: above −0.5 means
    // the global basin was found.
    for (std::uint64_t seed : {1, 2, 3}) {
        GeneticAlgorithm ga(box(10, -5.12, 5.12), {}, seed);
        run(ga, rastrigin, 1);
        const double initial = ga.stats().bestFitness;
        run(ga, rastrigin, 200); // 18150 evaluations
        EXPECT_GT(ga.stats().bestFitness, -0.5) << "seed " << seed << " initial " << initial;
    }
}

TEST(GeneticAlgorithm, ReachesTheRosenbrockValley)
{
    // Honest limit: 5 % uniform mutation per gene and clamping let the GA find
    // the curved valley of 10-D Rosenbrock quickly (random points score
    // −10³…−10⁴) but not follow it to the optimum.
    const Function rosenbrock = [](const Eigen::VectorXd &x) {
        double s = 0;
        for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
            s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
        return -s;
    };
    for (std::uint64_t seed : {1, 2, 3}) {
        GeneticAlgorithm ga(box(10, -2.048, 2.048), {}, seed);
        run(ga, rosenbrock, 100);
        EXPECT_GT(ga.stats().bestFitness, -9.5) << "seed " << seed;
    }
}

TEST(GeneticAlgorithm, StatsDescribeThePopulation)
{
    GeneticAlgorithm ga(box(5, -5, 5), {}, 8);
    EXPECT_EQ(ga.stats().iteration, 0);
    EXPECT_EQ(ga.stats().best.size(), 0);
    run(ga, sphere, 4);
    const OptimizerStats s = ga.stats();
    double sum = 0, squares = 0, best = -1e300;
    for (const auto &i : ga.population()) {
        sum += i.fitness;
        best = std::max(best, i.fitness);
    }
    const double mean = sum / 150;
    for (const auto &i : ga.population())
        squares += (i.fitness - mean) * (i.fitness - mean);
    EXPECT_EQ(s.iteration, 4);
    EXPECT_NEAR(s.meanFitness, mean, 1e-12);
    EXPECT_NEAR(s.stdFitness, std::sqrt(squares / 150), 1e-12);
    EXPECT_EQ(s.bestFitness, best);
    EXPECT_EQ(s.bestFitness, sphere(s.best));
}

TEST(FitnessEstimation, FewerTrueEvaluationsAndStillImproves)
{
    const int generations = 100;
    for (std::uint64_t seed : {1, 2, 3}) {
        GeneticAlgorithm ga(box(10, -5, 5), {}, seed), fega(box(10, -5, 5), fe(), seed);
        run(ga, sphere, generations);
        run(fega, sphere, 1);
        const double initial = fega.stats().bestFitness;
        long long estimatedInPopulation = 0;
        for (int g = 1; g < generations; ++g) {
            const std::vector<GeneticAlgorithm::Individual> before = fega.population();
            const auto [lowest, highest] = std::minmax_element(
                before.begin(), before.end(), [](const auto &a, const auto &b) { return a.fitness < b.fitness; });
            const auto batch = fega.ask();
            EXPECT_GE(batch.size(), 1u); // P'_E = 0.6 of 90: never none in practice
            fega.tell(evaluate(batch, sphere));
            // An estimate is a convex combination of parents' fitness values.
            for (const auto &i : fega.population())
                if (i.reliability < 1) {
                    const bool kept = std::any_of(before.begin(), before.end(),
                                                  [&](const auto &b) { return b.x == i.x; });
                    if (!kept) {
                        EXPECT_GE(i.fitness, lowest->fitness - 1e-12);
                        EXPECT_LE(i.fitness, highest->fitness + 1e-12);
                        EXPECT_GE(i.reliability, 0.7); // r_min
                    }
                }
        }
        for (const auto &i : fega.population())
            estimatedInPopulation += i.reliability < 1;
        const OptimizerStats s = fega.stats();
        EXPECT_EQ(fega.trueEvaluations() + s.estimatedEvaluations, 150 + 90 * (generations - 1));
        // Measured 60–61 % of GA's 9060 over seeds 1–10: nearly only the P'_E floor.
        EXPECT_LT(fega.trueEvaluations(), ga.trueEvaluations() * 0.7) << "seed " << seed;
        // At least P'_E of the children are evaluated (minus 5 SE).
        EXPECT_GT(fega.trueEvaluations() - 150, 0.6 * 90 * (generations - 1) - 5 * std::sqrt(0.24 * 90 * 99));
        EXPECT_GT(estimatedInPopulation, 0);
        // The reported best is a true value, never an estimate.
        EXPECT_EQ(s.bestFitness, sphere(s.best));
        // Measured −2.5e-5 … −1.2e-3 over seeds 1–10.
        EXPECT_GT(s.bestFitness, -0.01) << "seed " << seed << " initial " << initial;
        EXPECT_GT(s.bestFitness, initial + 10);
    }
}

TEST(FitnessEstimation, NoEstimatesWithRMinOne)
{
    GaSettings s = fe();
    s.rMin = 1.0;
    s.trueEvaluationFloor = 0.0;
    GeneticAlgorithm ga(box(4, -5, 5), s, 9);
    run(ga, sphere, 1);
    for (int g = 0; g < 10; ++g)
        EXPECT_EQ(step(ga, sphere), 90u);
    EXPECT_EQ(ga.stats().estimatedEvaluations, 0);
}

TEST(GeneticAlgorithm, DeterministicBySeed)
{
    for (bool estimation : {false, true}) {
        GaSettings s;
        s.fitnessEstimation = estimation;
        GeneticAlgorithm a(box(6, -5, 5), s, 42), b(box(6, -5, 5), s, 42), c(box(6, -5, 5), s, 43);
        for (int g = 0; g < 10; ++g) {
            const auto batch = a.ask();
            ASSERT_EQ(batch, b.ask());
            if (g == 0) {
                EXPECT_NE(batch, c.ask());
            }
            a.tell(evaluate(batch, rastrigin));
            b.tell(evaluate(batch, rastrigin));
        }
        EXPECT_EQ(a.saveState(), b.saveState());
    }
}

TEST(Checkpoint, ResumesBitIdentically)
{
    for (bool estimation : {false, true}) {
        GaSettings s;
        s.fitnessEstimation = estimation;
        GeneticAlgorithm whole(box(8, -5, 5), s, 77), first(box(8, -5, 5), s, 77);
        std::vector<std::vector<Eigen::VectorXd>> batches;
        for (int g = 0; g < 6; ++g) {
            batches.push_back(whole.ask());
            whole.tell(evaluate(batches.back(), rastrigin));
        }
        run(first, rastrigin, 3);
        // Through JSON text, into an optimizer with another seed.
        const QByteArray text = QJsonDocument(first.saveState()).toJson();
        GeneticAlgorithm resumed(box(8, -5, 5), s, 12345);
        ASSERT_TRUE(succeeded(resumed.restoreState(QJsonDocument::fromJson(text).object())));
        EXPECT_EQ(resumed.saveState(), first.saveState());
        for (int g = 3; g < 6; ++g) {
            const auto batch = resumed.ask();
            ASSERT_EQ(batch, batches[std::size_t(g)]) << "generation " << g;
            resumed.tell(evaluate(batch, rastrigin));
        }
        const OptimizerStats a = whole.stats(), b = resumed.stats();
        EXPECT_EQ(a.iteration, b.iteration);
        EXPECT_EQ(a.bestFitness, b.bestFitness);
        EXPECT_EQ(a.best, b.best);
        EXPECT_EQ(a.meanFitness, b.meanFitness);
        EXPECT_EQ(a.stdFitness, b.stdFitness);
        EXPECT_EQ(a.estimatedEvaluations, b.estimatedEvaluations);
        ASSERT_EQ(whole.population().size(), resumed.population().size());
        for (std::size_t i = 0; i < whole.population().size(); ++i) {
            EXPECT_EQ(whole.population()[i].x, resumed.population()[i].x);
            EXPECT_EQ(whole.population()[i].fitness, resumed.population()[i].fitness);
            EXPECT_EQ(whole.population()[i].reliability, resumed.population()[i].reliability);
        }
        EXPECT_EQ(whole.saveState(), resumed.saveState());
    }
}

TEST(Checkpoint, KeepsAPendingAsk)
{
    GeneticAlgorithm a(box(5, -5, 5), fe(), 5);
    run(a, sphere, 2);
    const auto batch = a.ask();
    GeneticAlgorithm b(box(5, -5, 5), fe(), 6);
    ASSERT_TRUE(succeeded(b.restoreState(QJsonDocument::fromJson(QJsonDocument(a.saveState()).toJson()).object())));
    EXPECT_EQ(b.ask(), batch);
    a.tell(evaluate(batch, sphere));
    b.tell(evaluate(batch, sphere));
    EXPECT_EQ(a.ask(), b.ask());
    // Before the first tell: the initial population is pending.
    GeneticAlgorithm c(box(5, -5, 5), {}, 7), d(box(5, -5, 5), {}, 8);
    const auto initial = c.ask();
    ASSERT_TRUE(succeeded(d.restoreState(c.saveState())));
    EXPECT_EQ(d.ask(), initial);
}

TEST(Checkpoint, RejectsForeignStatesAndStaysUnchanged)
{
    GeneticAlgorithm ga(box(5, -5, 5), {}, 1), fega(box(5, -5, 5), fe(), 1), wide(box(6, -5, 5), {}, 1);
    run(ga, sphere, 2);
    run(fega, sphere, 2);
    run(wide, sphere, 2);
    const QJsonObject before = ga.saveState();
    std::string error;
    error = errorOf(ga.restoreState(fega.saveState())).message;
    EXPECT_NE(error.find("method"), std::string::npos) << error;
    error.clear();
    error = errorOf(ga.restoreState(wide.saveState())).message;
    EXPECT_NE(error.find("dimension"), std::string::npos) << error;
    GeneticAlgorithm shifted(box(5, -4, 5), {}, 1);
    EXPECT_FALSE(ga.restoreState(shifted.saveState()));

    QJsonObject broken = before;
    QJsonArray population = broken["population"].toArray();
    population.removeLast();
    broken["population"] = population;
    EXPECT_FALSE(ga.restoreState(broken));
    broken = before;
    broken["random"] = "not a generator";
    EXPECT_FALSE(ga.restoreState(broken));
    broken = before;
    broken["asked"] = QJsonArray{5, 3};
    EXPECT_FALSE(ga.restoreState(broken));
    EXPECT_FALSE(ga.restoreState(QJsonObject{}));
    EXPECT_EQ(ga.saveState(), before);
}
