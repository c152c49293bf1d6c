// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace loco {

// CPG parameter counts for m modules (thesis 3.1.1, 3.1.2 and 4.3.3).
struct ParameterCounts
{
    int sine = 0;          // f, A, phi per module: 3m
    int nonlinear = 0;     // f, R, theta0 per module plus w_ij, phi_ij: 2m^2 + m
    int fbNonlinear = 0;   // f, R, theta0 plus w_ij (no phi_ij): m^2 + 2m
};

constexpr ParameterCounts parameterCounts(int m)
{
    return {3 * m, 2 * m * m + m, m * m + 2 * m};
}

} // namespace loco
