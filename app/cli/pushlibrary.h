// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "linkcommand.h"

#include "gait/gait.h"
#include "gait/gaitlibrary.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <utility>

namespace loco::cli {

// Whether the file's bytes are a gait library's JSON (its "format"), so
// loco push and loco trial take a library where they take a gait.
bool isGaitLibraryJson(const QByteArray &bytes);

// A gait file (with its bytes, as they go to the robot) or a gait library.
struct GaitOrLibrary
{
    std::optional<std::pair<Gait, QByteArray>> gait;
    std::optional<GaitLibrary> library;
};
// Reads `path` once (a pipe too) within the gait file limit and parses it
// as what its "format" says; prints the problem and returns nullopt on bad input.
std::optional<GaitOrLibrary> loadGaitOrLibrary(const QString &path);

struct LibraryPushOptions
{
    bool start = false;
    double seconds = 10;
    bool detach = false;   // start detached and leave: the robot goes on alone
    bool adapt = true;     // set-adaptation before the start
};

// loco push LIB.json: uploads the library as a bundle (signed when the
// robot is paired), optionally runs it on the robot's oscillators and prints
// every gait switch the robot reports.
int pushLibraryCommand(LinkCommand &link, const QString &path, const GaitLibrary &library,
                       const LibraryPushOptions &options);

} // namespace loco::cli
