// SPDX-License-Identifier: GPL-3.0-or-later
// CPG dynamics: the sine closed form, the nonlinear amplitude and phase locking, feedback, reset and allocation.
#include "cpgtestsupport.h"
#include "allocationcounter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace loco {
namespace {

using namespace loco::cpgtest;

// ---------------------------------------------------------------- sine

TEST(SineCpg, MatchesClosedFormExactly)
{
    const std::vector<double> f = {0.2, 0.05, 0.13, 0.0};
    const std::vector<double> a = {kPi / 5, 0.3, 0.1, 0.4};
    const std::vector<double> phi = {0.0, kPi / 3, 5.9, 1.0};
    std::vector<double> p;
    for (std::size_t i = 0; i < f.size(); ++i)
        p.insert(p.end(), {f[i], a[i], phi[i]});
    std::unique_ptr<Cpg> cpg = makeCpg(CpgKind::Sine, 4, p);
    ASSERT_NE(cpg, nullptr);

    auto expectClosedForm = [&](int n) {
        const double t = cpg->time();
        EXPECT_NEAR(t, n * kDt, 1e-9);
        for (std::size_t i = 0; i < f.size(); ++i)
            EXPECT_DOUBLE_EQ(cpg->targets()[i], a[i] * std::sin(2.0 * kPi * f[i] * t + phi[i]))
                << "module " << i + 1 << " t=" << t;
    };
    expectClosedForm(0);
    const int steps = stepsFor(100, kDt);
    for (int n = 1; n <= steps; ++n) {
        cpg->step(kDt, {});
        if (n % 97 == 0 || n == steps)
            expectClosedForm(n);
    }
    // f = 0 holds A sin(phi) for ever.
    EXPECT_DOUBLE_EQ(cpg->targets()[3], 0.4 * std::sin(1.0));
}

TEST(SineCpg, FollowsTimeOfVariableSteps)
{
    std::unique_ptr<Cpg> cpg = makeCpg(CpgKind::Sine, 1, std::vector<double>{0.1, 0.5, 0.0});
    ASSERT_NE(cpg, nullptr);
    for (double dt : {0.001, 0.02, 0.5, 1.0, 0.0, 0.479})
        cpg->step(dt, {});
    EXPECT_NEAR(cpg->time(), 2.0, 1e-12);
    // sin(2 pi 0.1 2) = sin(0.4 pi)
    EXPECT_NEAR(cpg->targets()[0], 0.5 * std::sin(0.4 * kPi), 1e-12);
}

// ---------------------------------------------------------------- nonlinear

TEST(NonlinearCpg, UncoupledSettlesToAmplitudeR)
{
    const std::vector<double> f = {0.1, 0.05, 0.15};
    const std::vector<double> r = {kPi / 5, 0.3, 0.1};
    const std::vector<double> theta0 = {0.0, 2.0, 5.0};
    auto cpg = makeNonlinear(CpgKind::Nonlinear,
                             nonlinearParameters(CpgKind::Nonlinear, f, r, theta0, zeros(3)), 3);
    ASSERT_NE(cpg, nullptr);
    // r starts at 0: the output must grow, not jump.
    EXPECT_EQ(cpg->targets()[0], 0.0);
    for (int n = 0; n < stepsFor(40, kDt); ++n)
        cpg->step(kDt, {});
    for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_NEAR(cpg->amplitudes()[i], r[i], 1e-5 * r[i]);
        EXPECT_NEAR(cpg->amplitudeRates()[i], 0.0, 1e-5);
    }

    // Over one full period of the slowest module: u in [0, 2R].
    std::vector<double> maxU(3, -1.0), minU(3, 1e9);
    for (int n = 0; n < stepsFor(1.0 / 0.05, kDt); ++n) {
        cpg->step(kDt, {});
        for (std::size_t i = 0; i < f.size(); ++i) {
            maxU[i] = std::max(maxU[i], cpg->targets()[i]);
            minU[i] = std::min(minU[i], cpg->targets()[i]);
        }
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        EXPECT_NEAR(maxU[i], 2 * r[i], 0.01 * 2 * r[i]) << "module " << i + 1;
        EXPECT_NEAR(minU[i], 0.0, 0.01 * r[i]) << "module " << i + 1;
        EXPECT_GE(minU[i], 0.0);
    }
}

TEST(NonlinearCpg, AmplitudeFollowsCriticallyDampedRise)
{
    // a = 1: r'' + r' + r/4 = R/4 with r(0) = r'(0) = 0 has the solution
    // r(t) = R (1 - (1 + t/2) e^(-t/2)): no overshoot, so u never exceeds 2R.
    const double r = 0.5;
    auto cpg = makeNonlinear(CpgKind::Nonlinear,
                             nonlinearParameters(CpgKind::Nonlinear, {0.1}, {r}, {0.0}, zeros(1)), 1);
    ASSERT_NE(cpg, nullptr);
    int n = 0;
    for (double t : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
        for (; n < stepsFor(t, kDt); ++n)
            cpg->step(kDt, {});
        const double expected = r * (1 - (1 + t / 2) * std::exp(-t / 2));
        EXPECT_NEAR(cpg->amplitudes()[0], expected, 1e-9) << "t=" << t;
        EXPECT_NEAR(cpg->amplitudeRates()[0], r * t / 4 * std::exp(-t / 2), 1e-9) << "t=" << t;
    }
}

TEST(NonlinearCpg, TwoSidedVariantSwingsBothWaysAndSettlesFaster)
{
    // nonlinear-2s: u = r cos theta spans -R..R (the thesis's form 0..2R),
    // and a = 10 gives r(t) = R (1 - (1 + 5t) e^(-5t)): 96 % of R after 1 s.
    const double r = 0.5, a = NonlinearCpg::kTwoSidedConvergence;
    auto cpg = makeNonlinear(CpgKind::NonlinearTwoSided,
                             nonlinearParameters(CpgKind::NonlinearTwoSided, {0.1}, {r}, {0.0}, zeros(1)), 1);
    ASSERT_NE(cpg, nullptr);
    double minU = 0, maxU = 0;
    int n = 0;
    for (double t : {1.0, 2.0, 5.0, 20.0}) {
        for (; n < stepsFor(t, kDt); ++n) {
            cpg->step(kDt, {});
            minU = std::min(minU, cpg->targets()[0]);
            maxU = std::max(maxU, cpg->targets()[0]);
            EXPECT_NEAR(cpg->targets()[0], cpg->amplitudes()[0] * std::cos(cpg->phases()[0]), 1e-15);
        }
        EXPECT_NEAR(cpg->amplitudes()[0], r * (1 - (1 + a * t / 2) * std::exp(-a * t / 2)), 1e-9) << "t=" << t;
    }
    EXPECT_NEAR(maxU, r, 0.01 * r);
    EXPECT_NEAR(minU, -r, 0.01 * r);
    // The same parameters in the thesis's form stay on one side.
    auto thesis = makeNonlinear(CpgKind::Nonlinear,
                                nonlinearParameters(CpgKind::Nonlinear, {0.1}, {r}, {0.0}, zeros(1)), 1);
    for (int k = 0; k < stepsFor(20, kDt); ++k) {
        thesis->step(kDt, {});
        EXPECT_GE(thesis->targets()[0], 0.0);
    }
}

TEST(NonlinearCpg, CouplingIsScaledByNeighbourAmplitude)
{
    // Module 2 has R = 0, so r_2 stays 0 and cannot pull module 1 however
    // strong w_12 is; module 1 still pulls module 2.
    const std::vector<double> p =
        nonlinearParameters(CpgKind::Nonlinear, {0.1, 0.1}, {0.5, 0.0}, {0.0, 2.0},
                            {{0, 1.0}, {1.0, 0}}, {{0, 1.0}, {1.0, 0}});
    auto cpg = makeNonlinear(CpgKind::Nonlinear, p, 2);
    ASSERT_NE(cpg, nullptr);
    for (int n = 0; n < stepsFor(20, kDt); ++n)
        cpg->step(kDt, {});
    const double uncoupled = 2 * kPi * 0.1 * cpg->time();
    EXPECT_NEAR(cpg->phases()[0], uncoupled, 1e-9);
    EXPECT_GT(std::abs(cpg->phases()[1] - (2.0 + uncoupled)), 0.1);
    EXPECT_EQ(cpg->targets()[1], 0.0);
}

TEST(NonlinearCpg, UncoupledFrequencyIsF)
{
    const std::vector<double> f = {0.1, 0.05, 0.15};
    const std::vector<double> r = {kPi / 5, 0.3, 0.1};
    const std::vector<double> theta0 = {1.0, 0.0, 4.0};
    auto cpg = makeNonlinear(CpgKind::Nonlinear,
                             nonlinearParameters(CpgKind::Nonlinear, f, r, theta0, zeros(3)), 3);
    ASSERT_NE(cpg, nullptr);
    for (int n = 0; n < stepsFor(40, kDt); ++n)
        cpg->step(kDt, {});

    // Upward zero crossings of u - R, interpolated between samples.
    std::vector<std::vector<double>> crossings(3);
    std::vector<double> previous(3);
    for (std::size_t i = 0; i < 3; ++i)
        previous[i] = cpg->targets()[i] - r[i];
    for (int n = 0; n < stepsFor(80, kDt); ++n) {
        const double t0 = cpg->time();
        cpg->step(kDt, {});
        for (std::size_t i = 0; i < 3; ++i) {
            const double value = cpg->targets()[i] - r[i];
            if (previous[i] < 0 && value >= 0)
                crossings[i].push_back(t0 + kDt * (-previous[i]) / (value - previous[i]));
            previous[i] = value;
        }
    }
    for (std::size_t i = 0; i < 3; ++i) {
        ASSERT_GE(crossings[i].size(), 3u) << "module " << i + 1;
        const double period = (crossings[i].back() - crossings[i].front())
                              / static_cast<double>(crossings[i].size() - 1);
        EXPECT_NEAR(1.0 / period, f[i], 0.01 * f[i]) << "module " << i + 1;
        // Uncoupled, the phase is exactly linear in time.
        EXPECT_NEAR(cpg->phases()[i], theta0[i] + 2 * kPi * f[i] * cpg->time(), 1e-9);
    }
}

struct LockCase
{
    double phi;    // phi_12; phi_21 = 2 pi - phi_12
    double weight; // w_12 = w_21
    double theta1;
    double theta2;
};

class CoupledPair : public ::testing::TestWithParam<LockCase>
{};

// theta_1' contains sin(theta_2 - theta_1 - phi_12) and theta_2' contains
// sin(theta_1 - theta_2 - phi_21): with phi_21 = -phi_12 the difference
// psi = theta_2 - theta_1 obeys psi' = -w (r_1 + r_2) sin(psi - phi_12) and
// locks at psi = phi_12 from anywhere but the unstable psi = phi_12 + pi.
TEST_P(CoupledPair, LocksToPhaseBias)
{
    const LockCase c = GetParam();
    const double phi21 = kTwoPi - c.phi;
    const std::vector<double> p = nonlinearParameters(
        CpgKind::Nonlinear, {0.1, 0.1}, {kPi / 5, kPi / 5}, {c.theta1, c.theta2},
        {{0, c.weight}, {c.weight, 0}}, {{0, c.phi}, {phi21, 0}});
    auto cpg = makeNonlinear(CpgKind::Nonlinear, p, 2);
    ASSERT_NE(cpg, nullptr);
    auto phaseError = [&] {
        return std::remainder(cpg->phases()[1] - cpg->phases()[0] - c.phi, kTwoPi);
    };
    const double initialError = std::abs(phaseError());
    ASSERT_GT(initialError, 0.5); // the test would be vacuous otherwise

    for (int n = 0; n < stepsFor(60, kDt); ++n)
        cpg->step(kDt, {});
    EXPECT_LT(std::abs(phaseError()), 0.01)
        << "theta2 - theta1 = " << cpg->phases()[1] - cpg->phases()[0];
    // Locked, the coupling terms vanish and both run at 2 pi f.
    const double before = cpg->phases()[0];
    for (int n = 0; n < stepsFor(10, kDt); ++n)
        cpg->step(kDt, {});
    EXPECT_NEAR((cpg->phases()[0] - before) / 10.0, 2 * kPi * 0.1, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(NonlinearCpg, CoupledPair,
                         ::testing::Values(LockCase{kPi / 2, 1.0, 0.0, 0.0},
                                           LockCase{kPi / 2, 1.0, 4.0, 1.0},
                                           LockCase{2 * kPi / 3, 0.5, 0.0, 0.0},
                                           LockCase{2 * kPi / 3, 0.5, 4.0, 1.0}));

TEST(NonlinearCpg, IgnoresMeasuredAngles)
{
    const std::vector<double> p =
        nonlinearParameters(CpgKind::Nonlinear, {0.1, 0.12}, {0.5, 0.4}, {0.0, 2.0},
                            {{0, 0.7}, {-0.4, 0}}, {{0, 1.0}, {3.0, 0}});
    std::unique_ptr<Cpg> a = makeCpg(CpgKind::Nonlinear, 2, p);
    std::unique_ptr<Cpg> b = makeCpg(CpgKind::Nonlinear, 2, p);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    const std::vector<double> measured = {1.0, -1.0};
    for (int n = 0; n < 2000; ++n) {
        a->step(kDt, {});
        b->step(kDt, measured);
    }
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(bits(a->targets()[i]), bits(b->targets()[i]));
}

// State after `steps` RK4 steps of size dt: phases, amplitudes, rates.
std::vector<double> nonlinearState(const std::vector<double> &p, int m, double dt, int steps)
{
    auto cpg = makeNonlinear(CpgKind::Nonlinear, p, m);
    for (int n = 0; n < steps; ++n)
        cpg->step(dt, {});
    std::vector<double> state;
    for (auto part : {cpg->phases(), cpg->amplitudes(), cpg->amplitudeRates()})
        state.insert(state.end(), part.begin(), part.end());
    return state;
}

double maxDifference(const std::vector<double> &a, const std::vector<double> &b)
{
    double d = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        d = std::max(d, std::abs(a[k] - b[k]));
    return d;
}

TEST(NonlinearCpg, Rk4IsFourthOrder)
{
    // Three strongly coupled modules, so the phase equation is genuinely
    // nonlinear over the 10 s.
    const std::vector<double> p = nonlinearParameters(
        CpgKind::Nonlinear, {0.12, 0.08, 0.15}, {0.5, kPi / 5, 0.3}, {0.3, 2.0, 4.5},
        {{0, 1.0, -0.8}, {0.9, 0, 0.7}, {-1.0, 0.6, 0}},
        {{0, 1.0, 2.5}, {5.0, 0, 0.4}, {3.5, 6.0, 0}});
    const double seconds = 10.0;
    const std::vector<double> reference = nonlinearState(p, 3, 1e-3, stepsFor(seconds, 1e-3));
    std::vector<double> errors;
    for (double dt : {0.4, 0.2, 0.1, 0.05})
        errors.push_back(maxDifference(nonlinearState(p, 3, dt, stepsFor(seconds, dt)), reference));
    for (std::size_t k = 1; k < errors.size(); ++k) {
        const double ratio = errors[k - 1] / errors[k];
        std::printf("RK4: error %.3g -> %.3g when halving dt, ratio %.2f, order %.2f\n",
                    errors[k - 1], errors[k], ratio, std::log2(ratio));
        // 16 for a 4th-order method; 2nd order would give 4.
        EXPECT_GT(ratio, 10.0) << "step " << k;
        EXPECT_LT(ratio, 25.0) << "step " << k;
    }
    EXPECT_LT(errors.back(), 1e-5);
}

// ---------------------------------------------------------------- fb-nonlinear

TEST(FbNonlinearCpg, ZeroCouplingEqualsNonlinearExactly)
{
    const std::vector<double> f = {0.1, 0.03, 0.15};
    const std::vector<double> r = {kPi / 5, 0.2, 0.45};
    const std::vector<double> theta0 = {0.0, 3.0, 6.0};
    // phi_ij of the nonlinear CPG are irrelevant with w = 0.
    std::vector<std::vector<double>> phi = {{0, 1.0, 2.0}, {3.0, 0, 4.0}, {5.0, 6.0, 0}};
    auto nonlinear = makeNonlinear(
        CpgKind::Nonlinear, nonlinearParameters(CpgKind::Nonlinear, f, r, theta0, zeros(3), phi), 3);
    auto fb = makeNonlinear(
        CpgKind::FbNonlinear, nonlinearParameters(CpgKind::FbNonlinear, f, r, theta0, zeros(3)), 3);
    ASSERT_NE(nonlinear, nullptr);
    ASSERT_NE(fb, nullptr);
    std::vector<double> measured(3);
    for (int n = 0; n < stepsFor(30, kDt); ++n) {
        for (std::size_t i = 0; i < 3; ++i)
            measured[i] = std::sin(0.01 * n + static_cast<double>(i)); // arbitrary, changing
        nonlinear->step(kDt, {});
        fb->step(kDt, measured);
        for (std::size_t i = 0; i < 3; ++i) {
            ASSERT_EQ(bits(fb->targets()[i]), bits(nonlinear->targets()[i])) << "step " << n;
            ASSERT_EQ(bits(fb->phases()[i]), bits(nonlinear->phases()[i])) << "step " << n;
        }
    }
}

TEST(FbNonlinearCpg, ReactsToMeasuredAngles)
{
    const std::vector<double> f = {0.1, 0.1};
    const std::vector<double> theta0 = {0.0, 1.0};
    const std::vector<std::vector<double>> w = {{0, 0.5}, {-0.3, 0}};
    const std::vector<double> p =
        nonlinearParameters(CpgKind::FbNonlinear, f, {0.5, 0.5}, theta0, w);
    auto still = makeNonlinear(CpgKind::FbNonlinear, p, 2);
    auto bent = makeNonlinear(CpgKind::FbNonlinear, p, 2);
    ASSERT_NE(still, nullptr);
    ASSERT_NE(bent, nullptr);
    const std::vector<double> level = {0.3, 0.3}; // equal angles: no feedback
    const std::vector<double> measured = {0.2, -0.4};
    const int steps = stepsFor(10, kDt);
    for (int n = 0; n < steps; ++n) {
        still->step(kDt, level);
        bent->step(kDt, measured);
    }
    const double t = bent->time();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_GT(std::abs(bent->targets()[i] - still->targets()[i]), 1e-3) << "module " << i + 1;
        // With constant measured angles the phase velocity is constant:
        // theta_i = theta0_i + (2 pi f_i + sum_j w_ij (m_j - m_i)) t.
        const std::size_t j = 1 - i;
        const double velocity = 2 * kPi * f[i] + w[i][j] * (measured[j] - measured[i]);
        EXPECT_NEAR(bent->phases()[i], theta0[i] + velocity * t, 1e-9) << "module " << i + 1;
        EXPECT_NEAR(still->phases()[i], theta0[i] + 2 * kPi * f[i] * t, 1e-9) << "module " << i + 1;
    }
    // The amplitude dynamics do not see the feedback.
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(bits(bent->amplitudes()[i]), bits(still->amplitudes()[i]));
}

TEST(FbNonlinearCpg, NeedsOneMeasuredAnglePerModule)
{
    std::unique_ptr<Cpg> cpg = makeCpg(CpgKind::FbNonlinear, 3, defaultParameters(CpgKind::FbNonlinear, 3));
    ASSERT_NE(cpg, nullptr);
    EXPECT_DEATH(cpg->step(kDt, {}), "broken precondition: .*one measured angle per module");
    EXPECT_DEATH(cpg->step(kDt, std::vector<double>{0.0, 0.0}),
                 "broken precondition: .*one measured angle per module");
    EXPECT_DEATH(cpg->step(kDt, std::vector<double>(4, 0.0)), "broken precondition: .*one measured angle per module");
    EXPECT_EQ(cpg->time(), 0.0); // each refused step died in a child process
    EXPECT_NO_THROW(cpg->step(kDt, std::vector<double>(3, 0.0)));
}

// ---------------------------------------------------------------- all kinds

// Runs `steps` steps; the fb CPG is fed its own previous targets as the
// measured angles, the closed loop it sees in the simulator.
std::vector<std::uint64_t> trajectory(Cpg &cpg, int steps)
{
    std::vector<std::uint64_t> out;
    std::vector<double> measured(static_cast<std::size_t>(cpg.moduleCount()));
    for (int n = 0; n < steps; ++n) {
        std::copy(cpg.targets().begin(), cpg.targets().end(), measured.begin());
        cpg.step(kDt, measured);
        for (double u : cpg.targets())
            out.push_back(bits(u));
        out.push_back(bits(cpg.time()));
    }
    return out;
}

TEST(Cpg, ResetReproducesTrajectoryBitIdentically)
{
    for (CpgKind kind : kAllKinds) {
        std::vector<double> p;
        for (const ParameterSpec &spec : cpgParameterSpecs(kind, 4)) // varied, inside the box
            p.push_back(spec.lower + (spec.upper - spec.lower) * (0.15 + 0.7 * std::abs(std::sin(3.7 * p.size()))));
        std::unique_ptr<Cpg> cpg = makeCpg(kind, 4, p);
        ASSERT_NE(cpg, nullptr);
        std::vector<std::uint64_t> initial;
        for (double u : cpg->targets())
            initial.push_back(bits(u));

        const std::vector<std::uint64_t> first = trajectory(*cpg, 4000);
        cpg->reset();
        EXPECT_EQ(cpg->time(), 0.0);
        std::vector<std::uint64_t> afterReset;
        for (double u : cpg->targets())
            afterReset.push_back(bits(u));
        EXPECT_EQ(afterReset, initial) << cpgKindName(kind);
        const std::vector<std::uint64_t> second = trajectory(*cpg, 4000);
        EXPECT_EQ(first, second) << cpgKindName(kind);
        EXPECT_NE(first.front(), first[first.size() - 2]) << "the trajectory should move";
    }
}

// The physics loop calls step() hundreds of times per second.
TEST(Cpg, StepDoesNotAllocate)
{
    for (CpgKind kind : kAllKinds) {
        const long beforeMake = test::allocationCount();
        std::unique_ptr<Cpg> cpg = makeCpg(kind, 6, defaultParameters(kind, 6));
        ASSERT_NE(cpg, nullptr);
        ASSERT_GT(test::allocationCount(), beforeMake) << "the allocation counter is not hooked in";
        const std::vector<double> measured(6, 0.1);
        const long before = test::allocationCount();
        double sum = 0;
        for (int n = 0; n < 1000; ++n) {
            cpg->step(kDt, measured);
            sum += cpg->targets()[0];
        }
        cpg->reset();
        const long after = test::allocationCount();
        EXPECT_EQ(after - before, 0) << cpgKindName(kind);
        EXPECT_TRUE(std::isfinite(sum));
    }
}

} // namespace
} // namespace loco
