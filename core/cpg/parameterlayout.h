// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpgkind.h"

#include <cstddef>

namespace loco {

// Where each value sits in a CPG's flat parameter vector: the one
// description of the layout that CPGs, gait files, optimizers, exports and
// the studio index by (cpgParameterSpecs names the same slots in the same
// order, with their bounds).
//
//   every kind starts with one oscillator per module, module-major, three
//   values each:  sine       f_i  A_i  phi_i
//                 nonlinear  f_i  R_i  theta0_i   (frequency, amplitude, phase)
//   then, for the nonlinear kinds, the coupling weights w_ij (every i, every
//   j != i, row-major), and, for nonlinear and nonlinear-2s but not
//   fb-nonlinear, the phase biases phi_ij in the same order.
class ParameterLayout
{
public:
    static constexpr std::size_t kPerModule = 3;

    constexpr ParameterLayout(CpgKind kind, std::size_t moduleCount) : m_kind(kind), m_modules(moduleCount) {}

    // Module `i`'s (0-based) oscillator values; the same slots in every kind.
    static constexpr std::size_t frequency(std::size_t i) { return kPerModule * i; }
    static constexpr std::size_t amplitude(std::size_t i) { return kPerModule * i + 1; }
    static constexpr std::size_t phase(std::size_t i) { return kPerModule * i + 2; }

    constexpr bool hasWeights() const { return m_kind != CpgKind::Sine; }
    constexpr bool hasPhaseBiases() const { return m_kind == CpgKind::Nonlinear || m_kind == CpgKind::NonlinearTwoSided; }

    // w_ij and phi_ij (0-based, j != i) of the nonlinear kinds.
    constexpr std::size_t weight(std::size_t i, std::size_t j) const { return oscillators() + pair(i, j); }
    constexpr std::size_t phaseBias(std::size_t i, std::size_t j) const { return oscillators() + pairs() + pair(i, j); }

    constexpr std::size_t moduleCount() const { return m_modules; }
    // 3m, 3m + m(m-1) = m^2 + 2m (fb-nonlinear), 3m + 2m(m-1) = 2m^2 + m.
    constexpr std::size_t size() const
    {
        return oscillators() + (hasWeights() ? pairs() : 0) + (hasPhaseBiases() ? pairs() : 0);
    }

private:
    constexpr std::size_t oscillators() const { return kPerModule * m_modules; }
    constexpr std::size_t pairs() const { return m_modules * (m_modules - (m_modules > 0 ? 1 : 0)); }
    // Row-major over j != i: row i holds m-1 entries, the diagonal skipped.
    constexpr std::size_t pair(std::size_t i, std::size_t j) const { return i * (m_modules - 1) + (j < i ? j : j - 1); }

    CpgKind m_kind;
    std::size_t m_modules;
};

} // namespace loco
