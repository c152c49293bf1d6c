// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs a real program (loco, loco-robotd's peers, check_urdf, gcc, ...) for
// the tests, bounded in time: a hung program fails the test instead of
// hanging ctest.
#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

#include <gtest/gtest.h>

#include <optional>

namespace loco::testsupport {

struct ProcessRun
{
    bool exitedNormally = false; // false when it crashed, hung or never started
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

inline ProcessRun runBounded(const QString &program, const QStringList &arguments, int timeoutMs,
                             const QString &workingDirectory = QString(),
                             const std::optional<QProcessEnvironment> &environment = std::nullopt)
{
    QProcess process;
    if (!workingDirectory.isEmpty())
        process.setWorkingDirectory(workingDirectory);
    if (environment)
        process.setProcessEnvironment(*environment);
    process.start(program, arguments);
    ProcessRun run;
    if (!process.waitForStarted(30000)) {
        ADD_FAILURE() << "cannot start " << program.toStdString() << ": " << process.errorString().toStdString();
        return run;
    }
    if (!process.waitForFinished(timeoutMs)) {
        ADD_FAILURE() << program.toStdString() << " " << arguments.join(QLatin1Char(' ')).toStdString()
                      << " did not finish";
        process.kill();
        process.waitForFinished(5000);
        return run;
    }
    run.exitedNormally = process.exitStatus() == QProcess::NormalExit;
    run.exitCode = process.exitCode();
    run.out = process.readAllStandardOutput();
    run.err = process.readAllStandardError();
    return run;
}

} // namespace loco::testsupport
