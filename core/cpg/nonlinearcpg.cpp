// SPDX-License-Identifier: GPL-3.0-or-later
#include "nonlinearcpg.h"

#include "contract.h"
#include "parameterlayout.h"

#include <cmath>
#include <cstddef>
#include <numbers>

namespace loco {

// a sets how fast r reaches R (critically damped, time constant 2/a);
// the thesis fixes a_i = 1 for every module.
double NonlinearCpg::convergence(CpgKind kind)
{
    return kind == CpgKind::NonlinearTwoSided ? kTwoSidedConvergence : 1.0;
}

NonlinearCpg::NonlinearCpg(CpgKind kind, int moduleCount, std::span<const double> parameters)
    : m_kind(kind)
    , m_convergence(convergence(kind))
    , m_moduleCount(moduleCount)
{
    if (kind == CpgKind::Sine)
        contractViolation("NonlinearCpg: kind must be one of the nonlinear kinds");
    if (moduleCount < 1 || parameters.size() != cpgParameterCount(kind, moduleCount))
        contractViolation("NonlinearCpg: wrong parameter count");

    const auto m = static_cast<std::size_t>(moduleCount);
    const ParameterLayout layout(kind, m);
    m_m = m;
    m_omega.resize(m);
    m_amplitude.resize(m);
    m_theta0.resize(m);
    for (std::size_t i = 0; i < m; ++i) {
        m_omega[i] = 2.0 * std::numbers::pi * parameters[layout.frequency(i)];
        m_amplitude[i] = parameters[layout.amplitude(i)];
        m_theta0[i] = parameters[layout.phase(i)];
    }

    // Dense matrices with a zero diagonal keep the inner loop branch-light;
    // the flat parameters skip the diagonal.
    m_weight.assign(m * m, 0.0);
    m_bias.assign(m * m, 0.0);
    for (std::size_t i = 0; i < m; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
            if (j == i)
                continue;
            m_weight[i * m + j] = parameters[layout.weight(i, j)];
            if (layout.hasPhaseBiases())
                m_bias[i * m + j] = parameters[layout.phaseBias(i, j)];
        }
    }

    m_phaseVelocity.assign(m, 0.0);
    m_state.resize(3 * m);
    m_k1.resize(3 * m);
    m_k2.resize(3 * m);
    m_k3.resize(3 * m);
    m_k4.resize(3 * m);
    m_scratch.resize(3 * m);
    m_targets.resize(m);
    reset();
}

void NonlinearCpg::reset()
{
    m_time = 0;
    for (std::size_t i = 0; i < m_m; ++i) {
        m_state[i] = m_theta0[i];
        m_state[m_m + i] = 0.0;
        m_state[2 * m_m + i] = 0.0;
    }
    updateTargets();
}

std::span<const double> NonlinearCpg::phases() const
{
    return std::span<const double>(m_state).subspan(0, m_m);
}

std::span<const double> NonlinearCpg::amplitudes() const
{
    return std::span<const double>(m_state).subspan(m_m, m_m);
}

std::span<const double> NonlinearCpg::amplitudeRates() const
{
    return std::span<const double>(m_state).subspan(2 * m_m, m_m);
}

void NonlinearCpg::derivative(std::span<const double> state, std::span<double> out) const
{
    const std::size_t m = m_m;
    const double *theta = state.data();
    const double *r = theta + m;
    const double *dr = r + m;
    for (std::size_t i = 0; i < m; ++i) {
        if (feedback()) {
            out[i] = m_phaseVelocity[i];
        } else {
            double coupling = 0.0;
            const double *w = &m_weight[i * m];
            const double *phi = &m_bias[i * m];
            for (std::size_t j = 0; j < m; ++j)
                coupling += w[j] * r[j] * std::sin(theta[j] - theta[i] - phi[j]);
            out[i] = m_omega[i] + coupling;
        }
        out[m + i] = dr[i];
        out[2 * m + i] = m_convergence * (m_convergence / 4.0 * (m_amplitude[i] - r[i]) - dr[i]);
    }
}

void NonlinearCpg::step(double dt, std::span<const double> measuredAngles)
{
    if (feedback()) {
        if (measuredAngles.size() != m_m)
            contractViolation("NonlinearCpg: fb-nonlinear needs one measured angle per module");
        // Same summation shape as the nonlinear coupling, so w = 0 gives
        // exactly 2 pi f in both kinds.
        for (std::size_t i = 0; i < m_m; ++i) {
            double coupling = 0.0;
            const double *w = &m_weight[i * m_m];
            for (std::size_t j = 0; j < m_m; ++j)
                coupling += w[j] * (measuredAngles[j] - measuredAngles[i]);
            m_phaseVelocity[i] = m_omega[i] + coupling;
        }
    }

    const std::size_t n = m_state.size();
    const double half = 0.5 * dt;
    derivative(m_state, m_k1);
    for (std::size_t k = 0; k < n; ++k)
        m_scratch[k] = m_state[k] + half * m_k1[k];
    derivative(m_scratch, m_k2);
    for (std::size_t k = 0; k < n; ++k)
        m_scratch[k] = m_state[k] + half * m_k2[k];
    derivative(m_scratch, m_k3);
    for (std::size_t k = 0; k < n; ++k)
        m_scratch[k] = m_state[k] + dt * m_k3[k];
    derivative(m_scratch, m_k4);
    const double sixth = dt / 6.0;
    for (std::size_t k = 0; k < n; ++k)
        m_state[k] += sixth * (m_k1[k] + 2.0 * m_k2[k] + 2.0 * m_k3[k] + m_k4[k]);

    m_time += dt;
    updateTargets();
}

void NonlinearCpg::updateTargets()
{
    // One-sided (thesis): bends a hinge one way only, 0 .. 2R. Two-sided:
    // the difference of a left and a right oscillator in antiphase, -R .. R.
    if (twoSided()) {
        for (std::size_t i = 0; i < m_m; ++i)
            m_targets[i] = m_state[m_m + i] * std::cos(m_state[i]);
        return;
    }
    for (std::size_t i = 0; i < m_m; ++i)
        m_targets[i] = m_state[m_m + i] * (1.0 + std::cos(m_state[i]));
}

} // namespace loco
