// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <QString>

#include <functional>
#include <optional>

namespace loco {

// What `loco experiment` was asked to do, and what it calls once the study is complete.
struct ExperimentOptions
{
    QString specPath;
    QString outDir;
    bool resume = false;
    std::optional<int> threads;   // overrides the spec's "threads"; 0: all cores
    // Called after the last run (also when --resume completes a study), in the
    // process that writes the study directory; an error fails the command.
    std::function<Result<void>(const QString &dir)> onFinished;
};

} // namespace loco
