// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitbytes.h"

#include "boundedfile.h"
#include "clisupport.h"

namespace loco::cli {

std::optional<std::pair<Gait, QByteArray>> loadGaitAndBytes(const QString &path)
{
    auto bytes = readBoundedFile(path, files::kGait);
    if (!bytes) {
        printError(bytes.error());
        return std::nullopt;
    }
    auto gait = gaitFromJson(std::string_view(bytes->constData(), static_cast<std::size_t>(bytes->size())),
                             path.toStdString());
    if (!gait) {
        printError(gait.error());
        return std::nullopt;
    }
    return std::pair{std::move(*gait), std::move(*bytes)};
}

} // namespace loco::cli
