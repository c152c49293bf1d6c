// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/robotclient.h"

#include <QCommandLineParser>
#include <QString>

#include <functional>
#include <optional>

namespace loco::cli {

// Shared plumbing of the hardware verbs (push, stop, telemetry,
// robot-info): --to and --timeout, a RobotClient on a QCoreApplication
// event loop, errors that name the peer, and the exit code.
class LinkCommand final
{
public:
    LinkCommand(QString verb, QCommandLineParser &parser);

    // Adds --to and --timeout to the parser.
    static void addOptions(QCommandLineParser &parser, double defaultTimeout);
    // Reads --to and --timeout; prints a usage error and returns false when bad.
    bool readOptions();

    RobotClient &client() { return m_client; }
    const QString &verb() const { return m_verb; }
    // Connects and calls `onConnected` once the robot said hello; returns the
    // exit code given to finish(). The --timeout deadline covers everything
    // until disarmDeadline().
    int run(const std::function<void()> &onConnected);
    void finish(int exitCode);
    // Prints "loco VERB: message" and finishes with `exitCode`.
    void fail(const QString &message, int exitCode);
    void disarmDeadline();
    double timeoutSeconds() const { return m_timeout; }

private:
    QString m_verb;
    QCommandLineParser &m_parser;
    RobotClient m_client;
    LinkUrl m_url;
    double m_timeout = 10;
    std::optional<int> m_exit;
    bool m_deadline = true;
    bool m_interrupted = false;
};

} // namespace loco::cli
