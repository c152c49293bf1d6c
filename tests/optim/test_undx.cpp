// SPDX-License-Identifier: GPL-3.0-or-later
// UNDX against Eqs. 3.4–3.8: the children of fixed parents are normal with
// mean x^p and covariance σ_ξ² d dᵀ + D² σ_η² (I − d dᵀ/|d|²). Moments are
// checked entrywise within 5 standard errors of the sample size; a sampler
// with the wrong secondary space must fail the same check.
#include "optim/undx.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <functional>

using namespace loco;

namespace {

constexpr int kSamples = 200000;
constexpr double kSigmaXi2 = 0.25;

struct Parents
{
    Eigen::VectorXd x1, x2, x3;
};

Parents sixDimensional()
{
    Eigen::VectorXd x1(6), x2(6), x3(6);
    x1 << 0.5, -1.0, 2.0, 0.0, 1.5, -0.5;
    x2 << 1.5, 0.0, 1.0, 0.5, 2.5, -1.5;
    x3 << -0.5, 1.0, 2.5, -1.0, 0.0, 1.0;
    return {x1, x2, x3};
}

double sigmaEta2(Eigen::Index n)
{
    return 0.35 * 0.35 / double(n);
}

Eigen::MatrixXd expectedCovariance(const Parents &p)
{
    const Eigen::Index n = p.x1.size();
    const Eigen::VectorXd d = p.x2 - p.x1;
    const double D = undxDistance(p.x1, p.x2, p.x3);
    const Eigen::MatrixXd ddT = d * d.transpose();
    return kSigmaXi2 * ddT
           + D * D * sigmaEta2(n) * (Eigen::MatrixXd::Identity(n, n) - ddT / d.squaredNorm());
}

struct Moments
{
    Eigen::VectorXd mean;
    Eigen::MatrixXd covariance;
};

Moments sampleMoments(const std::function<Eigen::VectorXd()> &draw, int count)
{
    Eigen::VectorXd first = draw();
    const Eigen::Index n = first.size();
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(n, n);
    // Centred on the first draw for numerical accuracy.
    for (int k = 1; k < count; ++k) {
        const Eigen::VectorXd y = draw() - first;
        sum += y;
        outer.noalias() += y * y.transpose();
    }
    const double m = count - 1;
    const Eigen::VectorXd meanY = sum / m;
    return {first + meanY, (outer - m * meanY * meanY.transpose()) / (m - 1)};
}

// Number of mean and covariance entries further than 5 standard errors from
// their expected values (normal theory: Var(S_jk) = (Σ_jj Σ_kk + Σ_jk²)/N).
int moreThanFiveSigma(const Moments &s, const Eigen::VectorXd &mean, const Eigen::MatrixXd &cov, int count)
{
    int bad = 0;
    const Eigen::Index n = mean.size();
    for (Eigen::Index j = 0; j < n; ++j) {
        bad += std::abs(s.mean[j] - mean[j]) > 5 * std::sqrt(cov(j, j) / count);
        for (Eigen::Index k = j; k < n; ++k) {
            const double se = std::sqrt((cov(j, j) * cov(k, k) + cov(j, k) * cov(j, k)) / count);
            bad += std::abs(s.covariance(j, k) - cov(j, k)) > 5 * se;
        }
    }
    return bad;
}

// Appendix B: e_1..e_{n−1} by Gram–Schmidt on (d, b_1, ..., b_n), dropping the
// standard vector that becomes dependent.
Eigen::MatrixXd gramSchmidtComplement(const Eigen::VectorXd &d)
{
    const Eigen::Index n = d.size();
    std::vector<Eigen::VectorXd> basis{d.normalized()};
    for (Eigen::Index i = 0; i < n && Eigen::Index(basis.size()) < n; ++i) {
        Eigen::VectorXd u = Eigen::VectorXd::Unit(n, i);
        for (const Eigen::VectorXd &e : basis)
            u -= u.dot(e) * e;
        if (u.norm() > 1e-9)
            basis.push_back(u.normalized());
    }
    Eigen::MatrixXd e(n, n - 1);
    for (Eigen::Index i = 1; i < n; ++i)
        e.col(i - 1) = basis[std::size_t(i)];
    return e;
}

} // namespace

TEST(Undx, DistanceMatchesEquation36)
{
    const Parents p = sixDimensional();
    const Eigen::VectorXd a = p.x3 - p.x1, d = p.x2 - p.x1;
    const double c = a.dot(d) / (a.norm() * d.norm());
    EXPECT_NEAR(undxDistance(p.x1, p.x2, p.x3), a.norm() * std::sqrt(1 - c * c), 1e-12);
    // On the line: D = 0 (Eq. 3.6 can give sqrt of a tiny negative there).
    EXPECT_EQ(undxDistance(p.x1, p.x2, p.x1 + 0.5 * d), 0.0);
}

TEST(Undx, ChildrenFollowEquations37And38)
{
    const Parents p = sixDimensional();
    Random random(11);
    const auto draw = [&] { return undx(p.x1, p.x2, p.x3, kSigmaXi2, sigmaEta2(6), random); };
    const Moments s = sampleMoments(draw, kSamples);
    EXPECT_EQ(moreThanFiveSigma(s, 0.5 * (p.x1 + p.x2), expectedCovariance(p), kSamples), 0)
        << "sample covariance\n" << s.covariance << "\nexpected\n" << expectedCovariance(p);
}

TEST(Undx, PrimaryAndSecondaryComponents)
{
    const Parents p = sixDimensional();
    const Eigen::VectorXd xp = 0.5 * (p.x1 + p.x2), d = p.x2 - p.x1, unit = d.normalized();
    const double D = undxDistance(p.x1, p.x2, p.x3);
    Random random(12);
    double along = 0, alongSquares = 0, perpSquares = 0;
    for (int k = 0; k < kSamples; ++k) {
        const Eigen::VectorXd y = undx(p.x1, p.x2, p.x3, kSigmaXi2, sigmaEta2(6), random) - xp;
        const double a = y.dot(unit);
        along += a;
        alongSquares += a * a;
        perpSquares += (y - a * unit).squaredNorm();
    }
    // Along d: N(0, σ_ξ²|d|²); Var of a sample variance is 2σ⁴/N.
    const double varAlong = kSigmaXi2 * d.squaredNorm();
    EXPECT_NEAR(along / kSamples, 0.0, 5 * std::sqrt(varAlong / kSamples));
    EXPECT_NEAR(alongSquares / kSamples, varAlong, 5 * varAlong * std::sqrt(2.0 / kSamples));
    // Across d: D² σ_η² χ²(n − 1), mean D² σ_η² (n − 1), variance 2 (n − 1) (D² σ_η²)².
    const double unitVar = D * D * sigmaEta2(6);
    EXPECT_NEAR(perpSquares / kSamples, 5 * unitVar, 5 * unitVar * std::sqrt(2.0 * 5 / kSamples));
}

TEST(Undx, SameDistributionAsGramSchmidtConstruction)
{
    const Parents p = sixDimensional();
    const Eigen::VectorXd d = p.x2 - p.x1;
    const Eigen::MatrixXd e = gramSchmidtComplement(d);
    ASSERT_LT((e.transpose() * e - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-12);
    ASSERT_LT((e.transpose() * d).norm(), 1e-12);
    const double D = undxDistance(p.x1, p.x2, p.x3);
    Random random(13);
    const auto draw = [&] {
        const double xi = std::sqrt(kSigmaXi2) * random.normal();
        Eigen::VectorXd eta(5);
        for (int i = 0; i < 5; ++i)
            eta[i] = std::sqrt(sigmaEta2(6)) * random.normal();
        return Eigen::VectorXd(0.5 * (p.x1 + p.x2) + xi * d + D * e * eta);
    };
    // Both are Gaussian; equal mean and covariance make them equal in law.
    const Moments s = sampleMoments(draw, kSamples);
    EXPECT_EQ(moreThanFiveSigma(s, 0.5 * (p.x1 + p.x2), expectedCovariance(p), kSamples), 0);
}

TEST(Undx, CheckRejectsAnUnprojectedSecondaryTerm)
{
    // The check is sharp enough to see n instead of n − 1 secondary dimensions.
    const Parents p = sixDimensional();
    const Eigen::VectorXd d = p.x2 - p.x1;
    const double D = undxDistance(p.x1, p.x2, p.x3);
    Random random(14);
    const auto wrong = [&] {
        const double xi = std::sqrt(kSigmaXi2) * random.normal();
        Eigen::VectorXd z(6);
        for (int i = 0; i < 6; ++i)
            z[i] = std::sqrt(sigmaEta2(6)) * random.normal();
        return Eigen::VectorXd(0.5 * (p.x1 + p.x2) + xi * d + D * z);
    };
    const Moments s = sampleMoments(wrong, kSamples);
    const int bad = moreThanFiveSigma(s, 0.5 * (p.x1 + p.x2), expectedCovariance(p), kSamples);
    EXPECT_GT(bad, 0);
}

TEST(Undx, IdenticalPrimaryParentsUseTheWholeSpace)
{
    // d = 0: no primary direction; child = x1 + D z with D = |x3 − x1|.
    const Parents p = sixDimensional();
    const double D = (p.x3 - p.x1).norm();
    EXPECT_DOUBLE_EQ(undxDistance(p.x1, p.x1, p.x3), D);
    Random random(15);
    const auto draw = [&] { return undx(p.x1, p.x1, p.x3, kSigmaXi2, sigmaEta2(6), random); };
    const Moments s = sampleMoments(draw, 50000);
    ASSERT_TRUE(s.mean.allFinite() && s.covariance.allFinite());
    const Eigen::MatrixXd cov = D * D * sigmaEta2(6) * Eigen::MatrixXd::Identity(6, 6);
    EXPECT_EQ(moreThanFiveSigma(s, p.x1, cov, 50000), 0);
}

TEST(Undx, DegenerateParentsGiveFiniteChildren)
{
    const Parents p = sixDimensional();
    Random random(16);
    // All three equal: the child is exactly that point.
    EXPECT_EQ(undx(p.x1, p.x1, p.x1, kSigmaXi2, sigmaEta2(6), random), p.x1);
    // x3 on the line (D = 0): the child stays on the line x1x2.
    const Eigen::VectorXd d = p.x2 - p.x1;
    for (int k = 0; k < 100; ++k) {
        const Eigen::VectorXd y = undx(p.x1, p.x2, p.x1 - 2 * d, kSigmaXi2, sigmaEta2(6), random) - p.x1;
        ASSERT_TRUE(y.allFinite());
        EXPECT_LT((y - y.dot(d) / d.squaredNorm() * d).norm(), 1e-12);
    }
    // One dimension: there is no secondary space at all.
    const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 1.0), b = Eigen::VectorXd::Constant(1, 3.0),
                          c = Eigen::VectorXd::Constant(1, -4.0);
    for (int k = 0; k < 100; ++k)
        ASSERT_TRUE(undx(a, b, c, kSigmaXi2, sigmaEta2(1), random).allFinite());
}

TEST(Undx, LinearInDimension)
{
    // An n×n matrix for n = 200 000 would need 320 GB; this must be instant.
    const Eigen::Index n = 200000;
    Random random(17);
    const Eigen::VectorXd x1 = Eigen::VectorXd::Zero(n), x2 = Eigen::VectorXd::Ones(n),
                          x3 = Eigen::VectorXd::LinSpaced(n, -1, 1);
    const Eigen::VectorXd child = undx(x1, x2, x3, kSigmaXi2, sigmaEta2(n), random);
    ASSERT_EQ(child.size(), n);
    EXPECT_TRUE(child.allFinite());
}

TEST(Undx, DeterministicBySeed)
{
    const Parents p = sixDimensional();
    Random a(99), b(99);
    for (int k = 0; k < 10; ++k)
        EXPECT_EQ(undx(p.x1, p.x2, p.x3, kSigmaXi2, sigmaEta2(6), a), undx(p.x1, p.x2, p.x3, kSigmaXi2, sigmaEta2(6), b));
}
