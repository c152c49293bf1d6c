// SPDX-License-Identifier: GPL-3.0-or-later
#include "stopcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"

#include <QElapsedTimer>

#include <cstdio>

namespace loco::cli {

int runStop(const QStringList &arguments)
{
    const QString verb = QStringLiteral("stop");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Stop a robot: back to the zero pose at the robot's slew limit, or with --emergency freeze every hinge "
        "where it is, at once."));
    LinkCommand::addOptions(parser, 5);
    parser.addOption({QStringLiteral("emergency"), QStringLiteral("Emergency stop: hold all hinges immediately.")});
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (!parser.positionalArguments().isEmpty()) {
        printUsageError(verb, QStringLiteral("usage: loco stop --to URL [--emergency]"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    RobotClient &client = link.client();
    const bool emergency = parser.isSet(QStringLiteral("emergency"));
    QElapsedTimer clock;
    QObject::connect(&client, &RobotClient::emergencyStopAcked, &client, [&] {
        std::printf("emergency stop acknowledged by %s in %.1f ms\n", qPrintable(client.peerName()),
                    double(clock.nsecsElapsed()) * 1e-6);
        link.finish(Success);
    });
    QObject::connect(&client, &RobotClient::commandAcked, &client, [&](MessageType type) {
        if (type != MessageType::Stop)
            return;
        std::printf("stop acknowledged by %s\n", qPrintable(client.peerName()));
        link.finish(Success);
    });
    QObject::connect(&client, &RobotClient::commandNacked, &client,
                     [&](MessageType, NackReason, const QString &message) {
                         link.fail(QStringLiteral("%1 refused stop: %2").arg(client.peerName(), message),
                                   RuntimeFailure);
                     });
    return link.run([&] {
        clock.start();
        if (emergency)
            client.emergencyStop();
        else
            client.stop();
    });
}

} // namespace loco::cli
