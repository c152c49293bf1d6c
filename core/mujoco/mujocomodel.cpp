// SPDX-License-Identifier: GPL-3.0-or-later
#include "mujocomodel.h"

#include <array>
#include <cstring>

namespace loco {

Result<MjModelPtr> loadMjcf(const std::string &xml, const std::string &name)
{
    // mjVFS holds 2000 names of 1000 bytes: far too big for the stack.
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const std::string file = name + ".xml";
    if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), static_cast<int>(xml.size())) != 0)
        return plainError("MuJoCo cannot hold the model " + file + " in memory");
    const int index = mj_findFileVFS(vfs.get(), file.c_str());
    std::memcpy(vfs->filedata[index], xml.data(), xml.size());
    std::array<char, 1000> error{};
    MjModelPtr model(mj_loadXML(file.c_str(), vfs.get(), error.data(), static_cast<int>(error.size())));
    mj_deleteVFS(vfs.get());
    if (!model)
        return plainError("MuJoCo refused the model " + file + ": " + error.data());
    if (error[0] != '\0')
        return plainError("MuJoCo warned about the model " + file + ": " + error.data());
    return model;
}

} // namespace loco
