#pragma once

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
    // process that writes the study directory; false (with a message) fails the command.
    std::function<bool(const QString &dir, QString *error)> onFinished;
};

} // namespace loco
