// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The event loop of a gtest program that drives Qt sockets itself: one
// QCoreApplication for the process, and a bounded wait that runs it.

#include <QCoreApplication>
#include <QElapsedTimer>

#include <string>

namespace loco::hwtest {

// Makes the process's QCoreApplication on first use; `name` is its argv[0].
inline void ensureCoreApp(const char *name)
{
    static std::string program = name;
    static int argc = 1;
    static char *argv[] = {program.data(), nullptr};
    static QCoreApplication app(argc, argv);
}

// Runs the event loop until `done()` or `timeoutMs`; the last `done()`.
template <typename Done>
bool waitFor(Done done, int timeoutMs = 10000)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

} // namespace loco::hwtest
