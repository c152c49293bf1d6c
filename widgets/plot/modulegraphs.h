// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "qcustomplotheader.h"

#include <vector>

namespace loco {

// A plot's graph for module `moduleId` (1-based) out of one graph per
// module, or nullptr when there is no such module.
inline QCPGraph *graphForModule(const std::vector<QCPGraph *> &graphs, int moduleId)
{
    return moduleId >= 1 && moduleId <= static_cast<int>(graphs.size()) ? graphs[static_cast<std::size_t>(moduleId - 1)]
                                                                          : nullptr;
}

} // namespace loco
