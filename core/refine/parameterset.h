// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "optim/bounds.h"

#include <Eigen/Core>

#include <optional>
#include <string_view>
#include <vector>

namespace loco {

// Which of a gait's parameters a refinement moves (docs/refinement.md,
// "Parameters"): a few trials go further in fewer dimensions.
enum class ParameterSetKind {
    All,             // every CPG parameter, within cpgParameterSpecs' bounds
    SharedFrequency, // one frequency shift for all modules, each module's amplitude and phase; couplings kept
};

std::string_view parameterSetName(ParameterSetKind kind); // "all", "shared-frequency"
std::optional<ParameterSetKind> parameterSetFromName(std::string_view name);

// The map between a gait's parameter vector and the searched coordinates,
// fixed by the start gait: reduce(start) is the search's start, and
// expand(reduce(start)) == start.
class ParameterSet final
{
public:
    // `start` holds cpgParameterCount(kind, moduleCount) values.
    ParameterSet(ParameterSetKind set, CpgKind kind, int moduleCount, std::vector<double> start);

    ParameterSetKind kind() const { return m_set; }
    int dimension() const { return m_bounds.dimension(); }
    const Bounds &bounds() const { return m_bounds; }
    Eigen::VectorXd start() const { return m_startReduced; }
    // The gait parameters of a point of the search box.
    std::vector<double> expand(const Eigen::VectorXd &point) const;

private:
    ParameterSetKind m_set;
    CpgKind m_kind;
    int m_modules;
    std::vector<double> m_start;
    std::vector<double> m_lower;   // of the full vector
    std::vector<double> m_upper;
    Bounds m_bounds;
    Eigen::VectorXd m_startReduced;
};

} // namespace loco
