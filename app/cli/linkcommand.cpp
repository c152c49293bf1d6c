// SPDX-License-Identifier: GPL-3.0-or-later
#include "linkcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "interruption.h"

#include <QCoreApplication>
#include <QTimer>

#include <cstdio>

namespace loco::cli {

LinkCommand::LinkCommand(QString verb, QCommandLineParser &parser) : m_verb(std::move(verb)), m_parser(parser) {}

void LinkCommand::addOptions(QCommandLineParser &parser, double defaultTimeout)
{
    parser.addOptions({
        {QStringLiteral("to"), QStringLiteral("The robot: tcp://HOST:PORT or serial:DEVICE[?baud=N]."),
         QStringLiteral("URL")},
        {QStringLiteral("timeout"),
         QStringLiteral("Give up after S seconds (default %1).").arg(defaultTimeout), QStringLiteral("S")},
    });
}

bool LinkCommand::readOptions()
{
    if (!m_parser.isSet(QStringLiteral("to"))) {
        printUsageError(m_verb, QStringLiteral("--to URL is required"));
        return false;
    }
    const auto url = LinkUrl::parse(m_parser.value(QStringLiteral("to")));
    if (!url) {
        printUsageError(m_verb, QStringLiteral("--to %1").arg(QString::fromStdString(url.error().toString())));
        return false;
    }
    m_url = *url;
    bool bad = false;
    if (const auto t = numberOption(m_parser, QStringLiteral("timeout"), m_verb, bad)) {
        if (!(*t > 0 && *t <= 3600)) {
            printUsageError(m_verb, QStringLiteral("--timeout must be in (0, 3600]"));
            return false;
        }
        m_timeout = *t;
    }
    return !bad;
}

void LinkCommand::finish(int exitCode)
{
    if (m_exit)
        return;
    m_exit = exitCode;
    QCoreApplication::exit(exitCode);
}

void LinkCommand::fail(const QString &message, int exitCode)
{
    if (!m_exit)
        std::fprintf(stderr, "loco %s: %s\n", qPrintable(m_verb), qPrintable(message));
    finish(exitCode);
}

void LinkCommand::disarmDeadline()
{
    m_deadline = false;
}

int LinkCommand::run(const std::function<void()> &onConnected)
{
    installInterruptionHandlers();
    bool first = true;
    QObject::connect(&m_client, &RobotClient::connected, &m_client, [this, &first, &onConnected] {
        if (!first)
            return; // a reconnection: the client resumes queued work itself
        first = false;
        if (m_client.robotIsUnpaired())
            std::fprintf(stderr, "loco %s: warning: %s is unpaired: it obeys anyone who can reach it\n",
                         qPrintable(m_verb), qPrintable(m_client.peerName()));
        else if (m_client.pairingMissing())
            std::fprintf(stderr, "loco %s: %s takes commands only from paired studios; pair first: loco pair %s\n",
                         qPrintable(m_verb), qPrintable(m_client.peerName()), qPrintable(m_client.peerName()));
        onConnected();
    });
    QObject::connect(&m_client, &RobotClient::errorOccurred, &m_client,
                     [this](const QString &message) { fail(message, RuntimeFailure); });
    QObject::connect(&m_client, &RobotClient::reconnecting, &m_client, [this](const QString &reason, int attempt) {
        std::fprintf(stderr, "loco %s: %s; reconnecting (%d)\n", qPrintable(m_verb), qPrintable(reason), attempt);
    });
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&deadline, &QTimer::timeout, &m_client, [this] {
        if (m_deadline)
            fail(QStringLiteral("%1: timed out after %2 s").arg(m_client.peerName()).arg(m_timeout), RuntimeFailure);
    });
    deadline.start(static_cast<int>(m_timeout * 1000));
    QTimer interrupt;
    QObject::connect(&interrupt, &QTimer::timeout, &m_client, [this] {
        if (interruptionRequested() && !m_interrupted) {
            m_interrupted = true;
            if (!m_client.isConnected())
                return fail(QStringLiteral("interrupted"), RuntimeFailure);
            // A ^C never leaves the robot moving on our account: stop, give
            // the stop a moment to be acknowledged, then leave.
            m_client.stop();
            QObject::connect(&m_client, &RobotClient::commandAcked, &m_client, [this](MessageType t) {
                if (t == MessageType::Stop)
                    fail(QStringLiteral("interrupted; robot stopped"), RuntimeFailure);
            });
            QTimer::singleShot(1000, &m_client, [this] { fail(QStringLiteral("interrupted"), RuntimeFailure); });
        }
    });
    interrupt.start(100);
    m_client.connectTo(m_url);
    const int code = m_exit ? *m_exit : QCoreApplication::exec();
    // Let queued frames (a final stop) leave before the sockets close.
    m_client.disconnectFromRobot();
    return m_exit.value_or(code);
}

} // namespace loco::cli
