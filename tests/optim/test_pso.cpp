// SPDX-License-Identifier: GPL-3.0-or-later
#include "../support/resultsupport.h"
#include "optim/particleswarm.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <vector>

namespace loco {
namespace {

using loco::testsupport::errorOf;
using loco::testsupport::whyNot;
using loco::testsupport::succeeded;

using Function = std::function<double(const Eigen::VectorXd &)>;

Bounds cube(int n, double lo, double hi)
{
    return {Eigen::VectorXd::Constant(n, lo), Eigen::VectorXd::Constant(n, hi)};
}

double negSphere(const Eigen::VectorXd &x)
{
    return -x.squaredNorm();
}

double negRosenbrock(const Eigen::VectorXd &x)
{
    double s = 0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
        s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
    return -s;
}

double negRastrigin(const Eigen::VectorXd &x)
{
    double s = 10.0 * double(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i)
        s += x[i] * x[i] - 10 * std::cos(2 * std::numbers::pi * x[i]);
    return -s;
}

// One ask/tell round; returns how many true evaluations it took.
int step(Optimizer &opt, const Function &f)
{
    const std::vector<Eigen::VectorXd> batch = opt.ask();
    std::vector<double> fitness;
    fitness.reserve(batch.size());
    for (const Eigen::VectorXd &x : batch)
        fitness.push_back(f(x));
    opt.tell(fitness);
    return int(batch.size());
}

long long run(Optimizer &opt, const Function &f, int iterations)
{
    long long evaluations = 0;
    for (int k = 0; k < iterations; ++k)
        evaluations += step(opt, f);
    return evaluations;
}

void expectSameStats(const OptimizerStats &a, const OptimizerStats &b)
{
    EXPECT_EQ(a.iteration, b.iteration);
    EXPECT_EQ(a.bestFitness, b.bestFitness);
    ASSERT_EQ(a.best.size(), b.best.size());
    for (Eigen::Index d = 0; d < a.best.size(); ++d)
        EXPECT_EQ(a.best[d], b.best[d]);
    EXPECT_EQ(a.meanFitness, b.meanFitness);
    EXPECT_EQ(a.stdFitness, b.stdFitness);
    EXPECT_EQ(a.estimatedEvaluations, b.estimatedEvaluations);
}

void expectSameBatch(const std::vector<Eigen::VectorXd> &a, const std::vector<Eigen::VectorXd> &b)
{
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].size(), b[i].size());
        for (Eigen::Index d = 0; d < a[i].size(); ++d)
            ASSERT_EQ(a[i][d], b[i][d]) << "particle " << i << " dimension " << d;
    }
}

PsoSettings feSettings()
{
    PsoSettings s;
    s.fitnessEstimation = true;
    return s;
}

TEST(Pso, FirstAskReturnsWholeSwarmInsideBox)
{
    const Bounds b = cube(4, -2, 3);
    ParticleSwarm pso(b, {}, 1);
    EXPECT_EQ(pso.method(), "pso");
    const auto batch = pso.ask();
    ASSERT_EQ(batch.size(), 20u);
    for (const Eigen::VectorXd &x : batch) {
        ASSERT_EQ(x.size(), 4);
        EXPECT_TRUE((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all());
    }
    // Not all the same point.
    EXPECT_NE(batch[0], batch[1]);

    ParticleSwarm fe(b, feSettings(), 1);
    EXPECT_EQ(fe.method(), "fe-pso");
    EXPECT_EQ(fe.ask().size(), 20u); // the initial swarm is always evaluated
    EXPECT_EQ(fe.stats().iteration, 0);
    EXPECT_EQ(fe.stats().best.size(), 0);
}

TEST(Pso, AskTwiceGivesSameBatch)
{
    ParticleSwarm pso(cube(3, -1, 1), feSettings(), 2);
    expectSameBatch(pso.ask(), pso.ask());
    step(pso, negSphere);
    expectSameBatch(pso.ask(), pso.ask());
}

TEST(Pso, TellRejectsWrongCountAndNonFinite)
{
    ParticleSwarm pso(cube(3, -1, 1), {}, 3);
    const std::vector<double> short_(19, 0.0);
    EXPECT_DEATH(pso.tell(short_), "broken precondition: .*expected 20 fitness values");
    const std::vector<double> long_(21, 0.0);
    EXPECT_DEATH(pso.tell(long_), "broken precondition: .*expected 20 fitness values");
    std::vector<double> nan(20, 0.0);
    nan[7] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_DEATH(pso.tell(nan), "broken precondition: .*fitness must be finite");
    // Each refused call died in a child process; this swarm still works.
    EXPECT_EQ(pso.stats().iteration, 0);
    EXPECT_EQ(pso.ask().size(), 20u);
    step(pso, negSphere);
    EXPECT_EQ(pso.stats().iteration, 1);
}

TEST(Pso, RejectsBadConstruction)
{
    EXPECT_DEATH(ParticleSwarm(Bounds{Eigen::VectorXd(0), Eigen::VectorXd(0)}, {}, 1),
                 "broken precondition: .*equal, nonzero dimension");
    EXPECT_DEATH(ParticleSwarm(Bounds{Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 0)}, {}, 1),
                 "broken precondition: .*finite with lower <= upper");
    PsoSettings s;
    s.particles = 0;
    EXPECT_DEATH(ParticleSwarm(cube(2, 0, 1), s, 1), "broken precondition: .*particles and tkeep");
    s = {};
    s.tkeep = 0;
    EXPECT_DEATH(ParticleSwarm(cube(2, 0, 1), s, 1), "broken precondition: .*particles and tkeep");
}

TEST(Pso, StatsAfterFirstTell)
{
    ParticleSwarm pso(cube(2, -1, 1), {}, 4);
    const auto batch = pso.ask();
    std::vector<double> fitness;
    for (std::size_t i = 0; i < batch.size(); ++i)
        fitness.push_back(double(i)); // 0..19: mean 9.5, population std √33.25
    pso.tell(fitness);
    const OptimizerStats s = pso.stats();
    EXPECT_EQ(s.iteration, 1);
    EXPECT_EQ(s.bestFitness, 19.0);
    EXPECT_EQ(s.best, batch[19]);
    EXPECT_DOUBLE_EQ(s.meanFitness, 9.5);
    EXPECT_DOUBLE_EQ(s.stdFitness, std::sqrt(33.25));
    EXPECT_EQ(s.estimatedEvaluations, 0);
}

TEST(Pso, SettingsTextListsEverything)
{
    PsoSettings s = feSettings();
    s.vmax = 0.15;
    const std::string text = ParticleSwarm(cube(2, 0, 1), s, 1).settingsText();
    for (const char *key : {"particles=20", "c1=2", "c2=2", "inertia=1", "vmax=0.15", "pc=0.25", "tkeep=10",
                            "fitnessEstimation=true", "rMin=0.8", "trueEvaluationFloor=0.6"})
        EXPECT_NE(text.find(key), std::string::npos) << key << " in " << text;
    EXPECT_EQ(text.find('\n'), std::string::npos);
}

// Maximizing Σ x pushes every particle against the upper faces.
TEST(Pso, PositionsStayInsideBounds)
{
    Bounds b;
    b.lower = Eigen::Vector3d(-1, 0, 10);
    b.upper = Eigen::Vector3d(1, 0.01, 20);
    for (bool fe : {false, true}) {
        PsoSettings s;
        s.fitnessEstimation = fe;
        s.vmax = 0.9; // big steps, so moves overshoot the box often
        ParticleSwarm pso(b, s, 5);
        const Function f = [](const Eigen::VectorXd &x) { return x.sum() + std::sin(7 * x[0]); };
        for (int k = 0; k < 300; ++k) {
            for (const Eigen::VectorXd &x : pso.ask())
                ASSERT_TRUE((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all())
                    << "iteration " << k << ": " << x.transpose();
            step(pso, f);
        }
        const OptimizerStats st = pso.stats();
        EXPECT_TRUE((st.best.array() >= b.lower.array()).all() && (st.best.array() <= b.upper.array()).all());
    }
}

TEST(Pso, NeighbourhoodsRegeneratedEveryTkeep)
{
    for (int tkeep : {3, 10}) {
        PsoSettings s;
        s.tkeep = tkeep;
        ParticleSwarm pso(cube(2, -1, 1), s, 6);
        const auto snapshot = [&] {
            std::vector<std::vector<int>> all;
            for (int i = 0; i < s.particles; ++i)
                all.push_back(pso.neighbourhood(i));
            return all;
        };
        // After t tells, the structure shown is the one pass t−1 used; it
        // changes at passes t_keep, 2 t_keep, ...
        auto before = snapshot();
        double neighbours = 0;
        int structures = 1;
        int asymmetric = 0;
        for (int t = 1; t <= 5 * tkeep + 1; ++t) {
            step(pso, negSphere);
            const auto now = snapshot();
            const bool regenerated = (t - 1) > 0 && (t - 1) % tkeep == 0;
            if (regenerated) {
                EXPECT_NE(now, before) << "t=" << t;
                ++structures;
            } else {
                EXPECT_EQ(now, before) << "t=" << t;
            }
            before = now;
            if (regenerated)
                for (int i = 0; i < s.particles; ++i) {
                    neighbours += double(now[std::size_t(i)].size());
                    for (int j : now[std::size_t(i)]) {
                        EXPECT_NE(j, i);
                        const auto &back = now[std::size_t(j)];
                        asymmetric += std::find(back.begin(), back.end(), i) == back.end() ? 1 : 0;
                    }
                }
        }
        EXPECT_EQ(structures, 6);
        // p_c (P − 1) = 4.75 neighbours on average; asymmetric links exist.
        EXPECT_NEAR(neighbours / (5.0 * s.particles), 0.25 * 19, 0.6);
        EXPECT_GT(asymmetric, 0);
    }
}

// Alg. 2 in its sequential form, G evaluated inside the particle loop, with
// the same random draws in the same order as ParticleSwarm (init: x then v
// per particle, then the neighbourhoods; per particle r1 then r2), the same
// neighbourhood rule and the same bounds handling. The batch optimizer must
// reproduce its trajectory exactly.
struct SequentialPso
{
    SequentialPso(const Bounds &b, const PsoSettings &s, std::uint64_t seed, Function g)
        : bounds(b), settings(s), random(seed), G(std::move(g))
    {
        const int n = b.dimension();
        vmax = s.vmax * b.range();
        for (int i = 0; i < s.particles; ++i) {
            Eigen::VectorXd xi(n), vi(n);
            for (int d = 0; d < n; ++d)
                xi[d] = random.uniform(b.lower[d], b.upper[d]);
            for (int d = 0; d < n; ++d)
                vi[d] = random.uniform(-vmax[d], vmax[d]);
            x.push_back(xi);
            v.push_back(vi);
        }
        // pbest_i := x_i, so G(pbest_j) of a neighbour j not yet visited in
        // the first pass is G(x_j) (G draws no random numbers).
        pbest = x;
        for (const Eigen::VectorXd &xi : x)
            pbestG.push_back(G(xi));
        neighbourhoods();
    }

    void neighbourhoods()
    {
        nb.assign(x.size(), {});
        for (std::size_t i = 0; i < x.size(); ++i)
            for (std::size_t j = 0; j < x.size(); ++j)
                if (j != i && random.chance(settings.pc))
                    nb[i].push_back(j);
    }

    // One pass of the repeat loop.
    void pass()
    {
        if (k > 0 && k % settings.tkeep == 0)
            neighbourhoods();
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double gx = G(x[i]);
            if (gx > pbestG[i]) {
                pbest[i] = x[i];
                pbestG[i] = gx;
            }
            Eigen::VectorXd gbest = pbest[i];
            double gbestG = pbestG[i];
            for (std::size_t j : nb[i])
                if (pbestG[j] > gbestG) {
                    gbest = pbest[j];
                    gbestG = pbestG[j];
                }
            x[i] = x[i] + v[i];
            for (int d = 0; d < x[i].size(); ++d)
                if (x[i][d] < bounds.lower[d] || x[i][d] > bounds.upper[d]) {
                    x[i][d] = std::clamp(x[i][d], bounds.lower[d], bounds.upper[d]);
                    v[i][d] = 0;
                    ++clamps;
                }
            const double r1 = random.uniform(), r2 = random.uniform();
            v[i] = settings.inertia * v[i] + settings.c1 * r1 * (pbest[i] - x[i]) + settings.c2 * r2 * (gbest - x[i]);
            for (int d = 0; d < x[i].size(); ++d)
                v[i][d] = std::clamp(v[i][d], -vmax[d], vmax[d]);
        }
        ++k;
    }

    Bounds bounds;
    PsoSettings settings;
    Random random;
    Function G;
    Eigen::VectorXd vmax;
    std::vector<Eigen::VectorXd> x, v, pbest;
    std::vector<double> pbestG;
    std::vector<std::vector<std::size_t>> nb;
    int k = 0;
    int clamps = 0;
};

TEST(Pso, BatchEqualsSequentialAlgorithm)
{
    struct Case
    {
        int n;
        PsoSettings settings;
    };
    PsoSettings tuned;
    tuned.particles = 13;
    tuned.inertia = 0.72;
    tuned.c1 = 1.5;
    tuned.c2 = 1.7;
    tuned.vmax = 0.5;
    tuned.pc = 0.4;
    tuned.tkeep = 4;
    for (const Case &c : {Case{3, PsoSettings{}}, Case{5, tuned}}) {
        const Bounds b = cube(c.n, -5.12, 5.12);
        ParticleSwarm batch(b, c.settings, 42);
        SequentialPso reference(b, c.settings, 42, negRastrigin);
        for (int k = 0; k < 80; ++k) {
            SCOPED_TRACE("iteration " + std::to_string(k));
            expectSameBatch(batch.ask(), reference.x);
            step(batch, negRastrigin);
            reference.pass();
        }
        expectSameBatch(batch.ask(), reference.x);
        EXPECT_GT(reference.clamps, 0); // the bounds rule was exercised
    }
}

TEST(Pso, DeterministicForASeed)
{
    for (bool fe : {false, true}) {
        PsoSettings s;
        s.fitnessEstimation = fe;
        ParticleSwarm a(cube(5, -5, 5), s, 77), b(cube(5, -5, 5), s, 77), c(cube(5, -5, 5), s, 78);
        run(a, negRosenbrock, 50);
        run(b, negRosenbrock, 50);
        run(c, negRosenbrock, 50);
        expectSameStats(a.stats(), b.stats());
        expectSameBatch(a.ask(), b.ask());
        EXPECT_NE(a.stats().bestFitness, c.stats().bestFitness);
    }
}

// Thresholds from DISABLED_MeasureConvergence (30 seeds, thesis settings):
// with ω = 1 and a scalar rnd per term the swarm keeps moving at up to v_max
// and converges slowly: sphere-10D best after 500 iterations has median
// −0.042, worst −0.077; after 1000, median −0.012, worst −0.029. The checks
// leave about 3× margin to the worst seed.
TEST(Pso, ConvergesOnSphere10D)
{
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        ParticleSwarm pso(cube(10, -5, 5), {}, seed);
        run(pso, negSphere, 500);
        const OptimizerStats s = pso.stats();
        EXPECT_EQ(s.iteration, 500);
        EXPECT_EQ(negSphere(s.best), s.bestFitness);
        EXPECT_GT(s.bestFitness, -0.25) << "seed " << seed;
        run(pso, negSphere, 500);
        EXPECT_GT(pso.stats().bestFitness, -0.1) << "seed " << seed;
        EXPECT_GE(pso.stats().bestFitness, s.bestFitness); // the best never gets worse
    }
}

// Measured over 30 seeds: 2-D after 300 iterations median −6e−4, worst
// −5.6e−3; 5-D after 1000 iterations median −1.2, worst −2.8 (from ~−1e4
// at the start).
TEST(Pso, ReachesReasonableRosenbrock)
{
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        ParticleSwarm pso2(cube(2, -5, 5), {}, seed);
        run(pso2, negRosenbrock, 300);
        EXPECT_GT(pso2.stats().bestFitness, -0.05) << "seed " << seed;
        ParticleSwarm pso5(cube(5, -5, 5), {}, seed);
        run(pso5, negRosenbrock, 1000);
        EXPECT_GT(pso5.stats().bestFitness, -10.0) << "seed " << seed;
    }
}

// FE-PSO on sphere-10D, 500 iterations, 30 seeds: ~6600 true evaluations
// instead of 10000, best median −0.081, worst −0.20.
TEST(FePso, FewerTrueEvaluationsAndStillConverges)
{
    const int iterations = 500;
    ParticleSwarm pso(cube(10, -5, 5), {}, 2015);
    ParticleSwarm fe(cube(10, -5, 5), feSettings(), 2015);
    const long long psoEvaluations = run(pso, negSphere, iterations);
    long long feEvaluations = 0;
    double bestTold = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < iterations; ++k) {
        const auto batch = fe.ask();
        std::vector<double> fitness;
        for (const auto &x : batch) {
            fitness.push_back(negSphere(x));
            bestTold = std::max(bestTold, fitness.back());
        }
        feEvaluations += long(batch.size());
        fe.tell(fitness);
    }
    const OptimizerStats s = fe.stats();
    EXPECT_EQ(psoEvaluations, 20LL * iterations);
    // Every position of a completed iteration was either simulated or estimated.
    EXPECT_EQ(feEvaluations + s.estimatedEvaluations, 20LL * iterations);
    EXPECT_LT(feEvaluations, psoEvaluations * 3 / 4);
    EXPECT_GE(feEvaluations, psoEvaluations * 6 / 10 - 200); // P'_E = 0.6 is a floor
    // The reported best is a true value: the best told, at a point whose
    // true fitness it is.
    EXPECT_EQ(s.bestFitness, bestTold);
    EXPECT_EQ(negSphere(s.best), s.bestFitness);
    EXPECT_GT(s.bestFitness, -0.6);
}

TEST(FePso, EstimatesOnlyWhenReliable)
{
    // r_min above any estimate's reliability: no estimation at all.
    PsoSettings s = feSettings();
    s.rMin = 1.01;
    ParticleSwarm fe(cube(4, -5, 5), s, 9);
    for (int k = 0; k < 30; ++k)
        EXPECT_EQ(step(fe, negSphere), 20);
    EXPECT_EQ(fe.stats().estimatedEvaluations, 0);

    // r_min = 0 and P'_E = 0: after the first iteration nothing is simulated.
    s.rMin = 0;
    s.trueEvaluationFloor = 0;
    ParticleSwarm lazy(cube(4, -5, 5), s, 9);
    EXPECT_EQ(step(lazy, negSphere), 20);
    const double best = lazy.stats().bestFitness;
    for (int k = 0; k < 10; ++k)
        EXPECT_EQ(step(lazy, negSphere), 0);
    EXPECT_EQ(lazy.stats().estimatedEvaluations, 200);
    EXPECT_EQ(lazy.stats().bestFitness, best); // estimates never become the reported best
}

std::vector<Eigen::VectorXd> vectorsOf(const QJsonObject &state, const char *key)
{
    std::vector<Eigen::VectorXd> result;
    for (const QJsonValue &row : state.value(key).toArray()) {
        const QJsonArray a = row.toArray();
        Eigen::VectorXd v(a.size());
        for (int d = 0; d < a.size(); ++d)
            v[d] = a.at(d).toDouble();
        result.push_back(v);
    }
    return result;
}

std::vector<RatedFitness> ratedOf(const QJsonObject &state, const char *key)
{
    std::vector<RatedFitness> result;
    for (const QJsonValue &pair : state.value(key).toArray())
        result.push_back({pair.toArray().at(0).toDouble(), pair.toArray().at(1).toDouble()});
    return result;
}

// Each estimated x^{k+1} carries Eqs. 3.13/3.14 over x^k, x^{k-1}, pbest^k
// and gbest^k (without x^{k-1} in the first iteration), recomputed here from
// the checkpoints before and after the tell.
TEST(FePso, EstimatesFromTheFourParents)
{
    PsoSettings s = feSettings();
    s.rMin = 0.5;
    const Bounds b = cube(3, -2, 2);
    ParticleSwarm fe(b, s, 31);
    int checked = 0, checkedFirst = 0;
    for (int k = 0; k < 40; ++k) {
        const QJsonObject before = fe.saveState();
        step(fe, negSphere);
        const QJsonObject after = fe.saveState();
        const auto x = vectorsOf(after, "x"), xk = vectorsOf(after, "previous"), older = vectorsOf(before, "previous");
        const auto pbest = vectorsOf(after, "pbest"), gbest = vectorsOf(after, "gbest");
        const auto xFit = ratedOf(after, "xFitness"), xkFit = ratedOf(after, "previousFitness");
        const auto olderFit = ratedOf(before, "previousFitness");
        const auto pbestFit = ratedOf(after, "pbestFitness"), gbestFit = ratedOf(after, "gbestFitness");
        const std::vector<int> &pending = fe.pendingParticles();
        for (int i = 0; i < s.particles; ++i) {
            if (std::find(pending.begin(), pending.end(), i) != pending.end())
                continue;
            const std::size_t u = std::size_t(i);
            std::vector<EstimationParent> parents{{&xk[u], xkFit[u]}};
            if (k > 0)
                parents.push_back({&older[u], olderFit[u]});
            parents.push_back({&pbest[u], pbestFit[u]});
            parents.push_back({&gbest[u], gbestFit[u]});
            const RatedFitness expected = estimateFitness(x[u], parents, b);
            EXPECT_EQ(xFit[u].fitness, expected.fitness) << "iteration " << k << " particle " << i;
            EXPECT_EQ(xFit[u].reliability, expected.reliability) << "iteration " << k << " particle " << i;
            EXPECT_LT(xFit[u].reliability, 1.0);
            EXPECT_GE(xFit[u].reliability, s.rMin);
            ++checked;
            checkedFirst += k == 0 ? 1 : 0;
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_GT(checkedFirst, 0);
}

void checkpointRoundTrip(const PsoSettings &settings, bool viaText)
{
    const Bounds b = cube(6, -3, 4);
    ParticleSwarm a(b, settings, 100);
    run(a, negRosenbrock, 7);

    ParticleSwarm first(b, settings, 100);
    run(first, negRosenbrock, 3);
    QJsonObject state = first.saveState();
    if (viaText) {
        const QByteArray text = QJsonDocument(state).toJson(QJsonDocument::Compact);
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(text, &parseError);
        ASSERT_EQ(parseError.error, QJsonParseError::NoError);
        state = doc.object();
    }
    ParticleSwarm resumed(b, settings, 999); // different seed: everything comes from the state
    ASSERT_TRUE(succeeded(resumed.restoreState(state)));
    expectSameStats(resumed.stats(), first.stats());
    expectSameBatch(resumed.ask(), first.ask());
    run(resumed, negRosenbrock, 4);
    expectSameStats(resumed.stats(), a.stats());
    expectSameBatch(resumed.ask(), a.ask());
    for (int i = 0; i < settings.particles; ++i)
        EXPECT_EQ(resumed.neighbourhood(i), a.neighbourhood(i));
    EXPECT_EQ(resumed.saveState(), a.saveState());
}

TEST(Pso, CheckpointRoundTrip)
{
    checkpointRoundTrip({}, false);
    checkpointRoundTrip({}, true);
    PsoSettings s;
    s.tkeep = 2; // a regeneration happens after the restore
    checkpointRoundTrip(s, true);
}

TEST(FePso, CheckpointRoundTrip)
{
    checkpointRoundTrip(feSettings(), false);
    checkpointRoundTrip(feSettings(), true);
}

TEST(Pso, RestoreRejectsOtherMethodOrDimension)
{
    ParticleSwarm pso(cube(3, -1, 1), {}, 1);
    run(pso, negSphere, 2);
    const QJsonObject before = pso.saveState();
    std::string error;

    ParticleSwarm fe(cube(3, -1, 1), feSettings(), 1);
    error = errorOf(pso.restoreState(fe.saveState())).message;
    EXPECT_NE(error.find("method"), std::string::npos) << error;

    error.clear();
    ParticleSwarm wide(cube(4, -1, 1), {}, 1);
    error = errorOf(pso.restoreState(wide.saveState())).message;
    EXPECT_NE(error.find("dimension"), std::string::npos) << error;

    error.clear();
    PsoSettings few;
    few.particles = 5;
    error = errorOf(pso.restoreState(ParticleSwarm(cube(3, -1, 1), few, 1).saveState())).message;
    EXPECT_FALSE(error.empty());

    // A damaged field late in the object must not leave half a restore.
    ParticleSwarm other(cube(3, -1, 1), {}, 2);
    run(other, negSphere, 5);
    QJsonObject broken = other.saveState();
    broken["random"] = QStringLiteral("not an engine state");
    error.clear();
    error = errorOf(pso.restoreState(broken)).message;
    EXPECT_NE(error.find("random"), std::string::npos) << error;
    broken = other.saveState();
    broken["pending"] = QJsonArray{0, 0};
    EXPECT_FALSE(pso.restoreState(broken));

    EXPECT_EQ(pso.saveState(), before);
}

} // namespace
} // namespace loco

namespace loco {
namespace {

// Not a check: prints the distribution over seeds that the thresholds above
// were chosen from. Run with --gtest_also_run_disabled_tests.
TEST(Pso, DISABLED_MeasureConvergence)
{
    struct Problem
    {
        const char *name;
        int n;
        Function f;
        int iterations;
        bool fe;
    };
    const std::vector<Problem> problems{
        {"sphere-10D pso", 10, negSphere, 500, false},   {"sphere-10D pso", 10, negSphere, 1000, false},
        {"sphere-10D fe-pso", 10, negSphere, 500, true}, {"sphere-10D fe-pso", 10, negSphere, 1000, true},
        {"rosenbrock-2D pso", 2, negRosenbrock, 300, false}, {"rosenbrock-5D pso", 5, negRosenbrock, 1000, false},
        {"rosenbrock-5D fe-pso", 5, negRosenbrock, 1000, true},
        {"sphere-10D pso w=0.7298 c=1.49618", 10, negSphere, 500, false}};
    for (const Problem &p : problems) {
        std::vector<double> best;
        long long evaluations = 0;
        for (std::uint64_t seed = 1; seed <= 30; ++seed) {
            PsoSettings s;
            s.fitnessEstimation = p.fe;
            if (std::string(p.name).find("w=") != std::string::npos) {
                s.inertia = 0.7298;
                s.c1 = s.c2 = 1.49618;
            }
            ParticleSwarm pso(cube(p.n, -5, 5), s, seed);
            evaluations += run(pso, p.f, p.iterations);
            best.push_back(pso.stats().bestFitness);
        }
        std::sort(best.begin(), best.end());
        std::cout << p.name << " " << p.iterations << " it over 30 seeds: worst " << best.front() << " median "
                  << best[best.size() / 2] << " best " << best.back() << ", mean true evaluations "
                  << double(evaluations) / 30 << "\n";
    }
}

} // namespace
} // namespace loco
