// SPDX-License-Identifier: GPL-3.0-or-later
#include "gridfile.h"

#include "gridlimits.h"
#include "gridwriter.h"
#include "atomicfile.h"
#include "boundedfile.h"

namespace loco {

static_assert(files::kRobot.limit == static_cast<std::int64_t>(grid::kMaxFileBytes));

GridParseResult loadGridFile(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kRobot);
    if (!bytes)
        return GridParseResult{Organism(), {bytes.error()}};
    return parseGrid(std::string_view(bytes->constData(), static_cast<std::size_t>(bytes->size())), path);
}

Result<void> saveGridFile(const Organism &organism, const std::string &path)
{
    return writeFileAtomically(QString::fromStdString(path), QByteArray::fromStdString(writeGrid(organism)));
}

} // namespace loco
