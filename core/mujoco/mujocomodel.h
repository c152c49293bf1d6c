// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace loco {

struct MjModelDeleter
{
    void operator()(mjModel *m) const { mj_deleteModel(m); }
};
struct MjDataDeleter
{
    void operator()(mjData *d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Compiles MJCF text in memory (MuJoCo's virtual file system: no temporary
// file). A warning of the compiler is an error too: a model that warns is
// not the model that was written.
Result<MjModelPtr> loadMjcf(const std::string &xml, const std::string &name);

} // namespace loco
