// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg.h"

#include <cstddef>
#include <span>
#include <vector>

namespace loco {

// The coupled nonlinear oscillators of thesis Eq. 3.2, their feedback
// variant (4.3.3), which differs only in the coupling term of the phase, and
// the two-sided variant nonlinear-2s (docs/simulation.md), which differs in
// the output and in how fast the amplitude settles:
//   nonlinear, nonlinear-2s: dtheta_i/dt = 2 pi f_i + sum_{j!=i} w_ij r_j sin(theta_j - theta_i - phi_ij)
//   fb-nonlinear:  dtheta_i/dt = 2 pi f_i + sum_{j!=i} w_ij (measured_j - measured_i)
//   all:           d2r_i/dt2   = a (a/4 (R_i - r_i) - dr_i/dt)
//                  a = 1 (thesis 4.2.4); nonlinear-2s: a = kTwoSidedConvergence
//   output:        u_i = r_i (1 + cos theta_i);  nonlinear-2s: u_i = r_i cos theta_i
// with r(0) = dr/dt(0) = 0 and theta_i(0) a parameter. Sign convention: the
// nonlinear coupling pulls theta_j - theta_i towards phi_ij, so a pair locks
// at theta_2 - theta_1 = phi_12 when phi_21 = -phi_12 (mod 2 pi).
// One class for both kinds so the shared amplitude dynamics and integrator
// cannot drift apart (with w = 0 the two kinds are bit-identical).
// Integrated with classic RK4; the measured angles are held constant over a
// step, so the feedback phase velocity is constant within it.
// Parameter layout (see cpgParameterSpecs): f_i R_i theta0_i per module, then
// w_ij for j != i row-major, then (nonlinear only) phi_ij in the same order.
class NonlinearCpg final : public Cpg
{
public:
    // a of the two-sided variant: r reaches 96 % of R after 1 s (thesis
    // a = 1: 59 % after 4 s), chosen by measurement (docs/simulation.md).
    static constexpr double kTwoSidedConvergence = 10.0;
    // a of a kind (1 for the thesis's kinds).
    static double convergence(CpgKind kind);

    // `kind` is one of the nonlinear kinds and `parameters` must have the
    // length cpgParameterCount(kind, moduleCount) (its contract,
    // contract.h); makeCpg checks sizes and finiteness before calling this.
    NonlinearCpg(CpgKind kind, int moduleCount, std::span<const double> parameters);

    CpgKind kind() const override { return m_kind; }
    int moduleCount() const override { return m_moduleCount; }
    void reset() override;
    void step(double dt, std::span<const double> measuredAngles) override;
    std::span<const double> targets() const override { return m_targets; }
    double time() const override { return m_time; }

    // The oscillator state, exposed for plots and tests. Phases are not
    // wrapped into [0, 2 pi): wrapping would make them jump in plots.
    std::span<const double> phases() const;          // theta_i, rad
    std::span<const double> amplitudes() const;      // r_i
    std::span<const double> amplitudeRates() const;  // dr_i/dt

private:
    // State layout: [theta_0..theta_{m-1}, r_0..r_{m-1}, dr_0..dr_{m-1}].
    void derivative(std::span<const double> state, std::span<double> out) const;
    void updateTargets();
    bool feedback() const { return m_kind == CpgKind::FbNonlinear; }
    bool twoSided() const { return m_kind == CpgKind::NonlinearTwoSided; }

    CpgKind m_kind;
    double m_convergence = 1.0; // a
    int m_moduleCount = 0;
    std::size_t m_m = 0;
    std::vector<double> m_omega;     // 2 pi f_i
    std::vector<double> m_amplitude; // R_i
    std::vector<double> m_theta0;
    std::vector<double> m_weight;    // w_ij, dense m x m, zero diagonal
    std::vector<double> m_bias;      // phi_ij, dense m x m, zero diagonal
    // Feedback phase velocity for the current step: fixed because the
    // measured angles are constant over it.
    std::vector<double> m_phaseVelocity;
    std::vector<double> m_state;
    std::vector<double> m_k1, m_k2, m_k3, m_k4, m_scratch; // RK4 workspace
    std::vector<double> m_targets;
    double m_time = 0;
};

} // namespace loco
