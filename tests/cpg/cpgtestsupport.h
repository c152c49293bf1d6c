// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Helpers the CPG tests share: step counts, parameter vectors, bit patterns.
#include "cpg/cpg.h"
#include "cpg/cpgkind.h"
#include "cpg/nonlinearcpg.h"
#include "cpg/sinecpg.h"
#include "organism/parametercounts.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

namespace loco::cpgtest {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kDt = 0.005; // the physics rate the studio runs at
inline constexpr auto &kAllKinds = kCpgKinds;

inline int stepsFor(double seconds, double dt)
{
    return static_cast<int>(std::lround(seconds / dt));
}

// Builds nonlinear / fb-nonlinear parameters in the documented layout from
// per-module vectors and dense m x m matrices (diagonal ignored).
inline std::vector<double> nonlinearParameters(CpgKind kind, const std::vector<double> &f,
                                        const std::vector<double> &r,
                                        const std::vector<double> &theta0,
                                        const std::vector<std::vector<double>> &w,
                                        const std::vector<std::vector<double>> &phi = {})
{
    const std::size_t m = f.size();
    std::vector<double> p;
    for (std::size_t i = 0; i < m; ++i) {
        p.push_back(f[i]);
        p.push_back(r[i]);
        p.push_back(theta0[i]);
    }
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j)
            if (j != i)
                p.push_back(w[i][j]);
    if (kind != CpgKind::FbNonlinear) {
        for (std::size_t i = 0; i < m; ++i)
            for (std::size_t j = 0; j < m; ++j)
                if (j != i)
                    p.push_back(phi.empty() ? 0.0 : phi[i][j]);
    }
    return p;
}

inline std::vector<std::vector<double>> zeros(std::size_t m)
{
    return std::vector<std::vector<double>>(m, std::vector<double>(m, 0.0));
}

inline std::unique_ptr<NonlinearCpg> makeNonlinear(CpgKind kind, const std::vector<double> &p, int m)
{
    std::unique_ptr<Cpg> cpg = makeCpg(kind, m, p);
    EXPECT_NE(cpg, nullptr);
    auto *nonlinear = dynamic_cast<NonlinearCpg *>(cpg.get());
    EXPECT_NE(nonlinear, nullptr);
    if (nonlinear == nullptr)
        return nullptr;
    cpg.release();
    return std::unique_ptr<NonlinearCpg>(nonlinear);
}

inline std::vector<double> defaultParameters(CpgKind kind, int m)
{
    std::vector<double> p;
    for (const ParameterSpec &spec : cpgParameterSpecs(kind, m))
        p.push_back(0.5 * (spec.lower + spec.upper));
    return p;
}

inline std::uint64_t bits(double value)
{
    return std::bit_cast<std::uint64_t>(value);
}

} // namespace loco::cpgtest
