// SPDX-License-Identifier: GPL-3.0-or-later
#include "parameterset.h"

#include "contract.h"
#include "cpg/cpg.h"
#include "cpg/parameterlayout.h"

#include <algorithm>

namespace loco {

std::string_view parameterSetName(ParameterSetKind kind)
{
    return kind == ParameterSetKind::All ? "all" : "shared-frequency";
}

std::optional<ParameterSetKind> parameterSetFromName(std::string_view name)
{
    if (name == "all")
        return ParameterSetKind::All;
    if (name == "shared-frequency")
        return ParameterSetKind::SharedFrequency;
    return std::nullopt;
}

ParameterSet::ParameterSet(ParameterSetKind set, CpgKind kind, int moduleCount, std::vector<double> start)
    : m_set(set), m_kind(kind), m_modules(moduleCount), m_start(std::move(start))
{
    const std::vector<ParameterSpec> specs = cpgParameterSpecs(kind, moduleCount);
    if (specs.empty() || specs.size() != m_start.size())
        contractViolation("refine: the start gait needs the CPG's parameter count");
    for (const ParameterSpec &s : specs) {
        m_lower.push_back(s.lower);
        m_upper.push_back(s.upper);
    }
    const auto n = static_cast<Eigen::Index>(m_start.size());
    if (set == ParameterSetKind::All) {
        m_bounds = Bounds{Eigen::Map<const Eigen::VectorXd>(m_lower.data(), n),
                          Eigen::Map<const Eigen::VectorXd>(m_upper.data(), n)};
        m_startReduced = m_bounds.clamp(Eigen::Map<const Eigen::VectorXd>(m_start.data(), n));
        return;
    }
    // Shared frequency: coordinate 0 shifts every module's frequency by the
    // same amount (so modules keep their ratios' offsets and the start is
    // exact), then amplitude and phase per module.
    const ParameterLayout layout(kind, static_cast<std::size_t>(moduleCount));
    double lowest = m_upper[0], highest = m_lower[0];
    for (int i = 0; i < moduleCount; ++i) {
        const double f = std::clamp(m_start[layout.frequency(i)], m_lower[layout.frequency(i)],
                                    m_upper[layout.frequency(i)]);
        lowest = std::min(lowest, f);
        highest = std::max(highest, f);
    }
    const int d = 1 + 2 * moduleCount;
    m_bounds.lower.resize(d);
    m_bounds.upper.resize(d);
    m_startReduced.resize(d);
    m_bounds.lower[0] = m_lower[layout.frequency(0)] - lowest;
    m_bounds.upper[0] = m_upper[layout.frequency(0)] - highest;
    m_startReduced[0] = 0;
    for (int i = 0; i < moduleCount; ++i) {
        for (int k = 0; k < 2; ++k) {
            const std::size_t slot = k == 0 ? layout.amplitude(i) : layout.phase(i);
            m_bounds.lower[1 + 2 * i + k] = m_lower[slot];
            m_bounds.upper[1 + 2 * i + k] = m_upper[slot];
            m_startReduced[1 + 2 * i + k] = std::clamp(m_start[slot], m_lower[slot], m_upper[slot]);
        }
    }
}

std::vector<double> ParameterSet::expand(const Eigen::VectorXd &point) const
{
    const Eigen::VectorXd p = m_bounds.clamp(point);
    std::vector<double> full = m_start;
    if (m_set == ParameterSetKind::All) {
        for (Eigen::Index i = 0; i < p.size(); ++i)
            full[i] = p[i];
        return full;
    }
    const ParameterLayout layout(m_kind, static_cast<std::size_t>(m_modules));
    for (int i = 0; i < m_modules; ++i) {
        const std::size_t f = layout.frequency(i);
        // The start's own frequency when the shift is 0, bit for bit.
        if (p[0] != 0)
            full[f] = std::clamp(std::clamp(m_start[f], m_lower[f], m_upper[f]) + p[0], m_lower[f], m_upper[f]);
        full[layout.amplitude(i)] = p[1 + 2 * i];
        full[layout.phase(i)] = p[2 + 2 * i];
    }
    return full;
}

} // namespace loco
