// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg.h"

#include <span>
#include <vector>

namespace loco {

// Thesis 3.1.1: u_i(t) = A_i sin(2 pi f_i t + phi_i), evaluated in closed
// form at the accumulated time, so there is no integration error to drift.
// Parameters (3m), module-major: f1 A1 phi1 f2 A2 phi2 ...
class SineCpg final : public Cpg
{
public:
    // `parameters` must hold 3 * moduleCount values (its contract,
    // contract.h); makeCpg checks sizes and finiteness before calling this.
    SineCpg(int moduleCount, std::span<const double> parameters);

    CpgKind kind() const override { return CpgKind::Sine; }
    int moduleCount() const override { return m_moduleCount; }
    void reset() override;
    void step(double dt, std::span<const double> measuredAngles) override;
    std::span<const double> targets() const override { return m_targets; }
    double time() const override { return m_time; }

private:
    void updateTargets();

    int m_moduleCount = 0;
    std::vector<double> m_omega;     // 2 pi f_i, rad/s
    std::vector<double> m_amplitude; // A_i
    std::vector<double> m_phase;     // phi_i
    std::vector<double> m_targets;
    double m_time = 0;
};

} // namespace loco
