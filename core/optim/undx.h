// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "random.h"

#include <Eigen/Core>

namespace loco {

// Unimodal Normal Distribution Crossover (thesis 3.2.2.1, Eqs. 3.4–3.8):
// child = x^p + ξ d + D Σ η_i e_i with x^p = (x1 + x2)/2, d = x2 − x1, D the
// distance of x3 from the line x1x2, ξ ~ N(0, σ_ξ²), η_i ~ N(0, σ_η²) and
// e_i an orthonormal basis of the complement of d.
//
// The secondary term is drawn without Gram–Schmidt (Appendix B): z ~ N(0, σ_η² I)
// projected off d has exactly the distribution of Σ η_i e_i, in O(n) and with
// no n×n matrix. With d = 0 there is no primary direction, so the whole of Rⁿ
// is secondary (z is used unprojected) and D = |x3 − x1|. Always draws n + 1
// normals. The child is not clamped to any box.
Eigen::VectorXd undx(const Eigen::VectorXd &x1, const Eigen::VectorXd &x2, const Eigen::VectorXd &x3,
                     double sigmaXi2, double sigmaEta2, Random &random);

// D of Eq. 3.6, computed as the length of the rejection of x3 − x1 from d
// (same value, but no cancellation inside a square root and no 0/0).
double undxDistance(const Eigen::VectorXd &x1, const Eigen::VectorXd &x2, const Eigen::VectorXd &x3);

} // namespace loco
