// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Benchmark functions (minimized) shared by test_cmaes and test_cmaes_vs_pagmo.

#include "optim/bounds.h"
#include "optim/random.h"

#include <Eigen/Core>
#include <Eigen/QR>

#include <cmath>

namespace loco::bench {

inline double sphere(const Eigen::VectorXd &x)
{
    return x.squaredNorm();
}

inline double rosenbrock(const Eigen::VectorXd &x)
{
    double f = 0;
    for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
        const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
        f += 100 * a * a + b * b;
    }
    return f;
}

// A fixed random rotation (QR of a Gaussian matrix), the same in every run.
inline Eigen::MatrixXd rotation(int n, std::uint64_t seed = 20240611)
{
    Random random(seed);
    Eigen::MatrixXd g(n, n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            g(r, c) = random.normal();
    return Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
}

// Ellipsoid with condition number 1e6 in rotated coordinates.
struct RotatedEllipsoid
{
    Eigen::MatrixXd rotation;
    Eigen::VectorXd axes;

    explicit RotatedEllipsoid(int n) : rotation(bench::rotation(n)), axes(n)
    {
        for (int i = 0; i < n; ++i)
            axes[i] = std::pow(1e6, n > 1 ? double(i) / (n - 1) : 0.0);
    }
    double operator()(const Eigen::VectorXd &x) const
    {
        return axes.dot((rotation * x).cwiseAbs2());
    }
};

inline Bounds box(int n, double lo, double hi)
{
    return {Eigen::VectorXd::Constant(n, lo), Eigen::VectorXd::Constant(n, hi)};
}

} // namespace loco::bench
