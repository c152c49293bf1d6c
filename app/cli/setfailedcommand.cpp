// SPDX-License-Identifier: GPL-3.0-or-later
#include "setfailedcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"
#include "sim/failurescenario.h"

#include <cstdio>

namespace loco::cli {

namespace {

SetFailed toMessage(const FailureScenario &scenario)
{
    SetFailed message;
    for (const auto &[id, failure] : scenario.failures())
        message.modules.push_back(
            FailedModule{static_cast<std::uint16_t>(id), static_cast<std::uint8_t>(failure.health), failure.value});
    return message;
}

} // namespace

int runSetFailed(const QStringList &arguments)
{
    const QString verb = QStringLiteral("set-failed");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Tell a robot which of its modules are failed, e.g. 2:stuck=0,4:limp,5:weak=0.3 (the complete set: modules\n"
        "not named are healthy; 'none' clears every failure). The robot holds stuck modules at their angle, lets\n"
        "limp ones go and weakens weak ones, and reports them as disabled in its telemetry."));
    parser.addPositionalArgument(QStringLiteral("failures"), QStringLiteral("MODULE:STATE[=VALUE],... or none."),
                                 QStringLiteral("FAILURES"));
    LinkCommand::addOptions(parser, 5);
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1) {
        printUsageError(verb, QStringLiteral("usage: loco set-failed FAILURES --to URL"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    const QString text = parser.positionalArguments().front();
    RobotClient &client = link.client();
    QObject::connect(&client, &RobotClient::commandAcked, &client, [&](MessageType type) {
        if (type != MessageType::SetFailed)
            return;
        std::printf("%s now has %s\n", qPrintable(client.peerName()),
                    text == QLatin1String("none") ? "no failed module" : qPrintable(QStringLiteral("failed modules ") + text));
        link.finish(Success);
    });
    QObject::connect(&client, &RobotClient::commandNacked, &client,
                     [&](MessageType, NackReason, const QString &message) {
                         link.fail(QStringLiteral("%1 refused set-failed: %2").arg(client.peerName(), message),
                                   RuntimeFailure);
                     });
    return link.run([&] {
        // Checked against the robot's own module count, which hello told.
        const auto scenario = parseFailuresArgument(text.toStdString(), static_cast<int>(client.hello().moduleIds.size()));
        if (!scenario) {
            link.fail(QStringLiteral("%1, column %2: %3; nothing sent to %4")
                          .arg(text)
                          .arg(scenario.error().column)
                          .arg(QString::fromStdString(scenario.error().message), client.peerName()),
                      BadInput);
            return;
        }
        client.setFailed(toMessage(*scenario));
    });
}

} // namespace loco::cli
