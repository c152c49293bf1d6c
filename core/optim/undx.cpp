// SPDX-License-Identifier: GPL-3.0-or-later
#include "undx.h"

#include <cmath>

namespace loco {

namespace {

// z minus its component along d; z itself when d = 0.
Eigen::VectorXd rejectFrom(const Eigen::VectorXd &z, const Eigen::VectorXd &d)
{
    const double dd = d.squaredNorm();
    if (!(dd > 0))
        return z;
    return z - (z.dot(d) / dd) * d;
}

} // namespace

double undxDistance(const Eigen::VectorXd &x1, const Eigen::VectorXd &x2, const Eigen::VectorXd &x3)
{
    return rejectFrom(x3 - x1, x2 - x1).norm();
}

Eigen::VectorXd undx(const Eigen::VectorXd &x1, const Eigen::VectorXd &x2, const Eigen::VectorXd &x3,
                     double sigmaXi2, double sigmaEta2, Random &random)
{
    const Eigen::Index n = x1.size();
    const Eigen::VectorXd d = x2 - x1;
    const double distance = undxDistance(x1, x2, x3);

    // Fixed draw order (ξ, then z_1..z_n) so a run depends on the seed only.
    const double xi = std::sqrt(sigmaXi2) * random.normal();
    const double sigmaEta = std::sqrt(sigmaEta2);
    Eigen::VectorXd z(n);
    for (Eigen::Index i = 0; i < n; ++i)
        z[i] = sigmaEta * random.normal();

    return 0.5 * (x1 + x2) + xi * d + distance * rejectFrom(z, d);
}

} // namespace loco
