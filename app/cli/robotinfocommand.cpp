// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotinfocommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

namespace loco::cli {

int runRobotInfo(const QStringList &arguments)
{
    const QString verb = QStringLiteral("robot-info");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Ask a robot who it is: id, firmware, modules, organism, gait."));
    LinkCommand::addOptions(parser, 5);
    parser.addOption({QStringLiteral("json"), QStringLiteral("Print a JSON object.")});
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    LinkCommand link(verb, parser);
    link.client().setOptions([] {
        RobotClient::Options o;
        o.reconnect = false;
        return o;
    }());
    if (!parser.positionalArguments().isEmpty()) {
        printUsageError(verb, QStringLiteral("usage: loco robot-info --to URL [--json]"));
        return BadInput;
    }
    if (!link.readOptions())
        return BadInput;
    const bool json = parser.isSet(QStringLiteral("json"));
    return link.run([&] {
        const Hello &h = link.client().hello();
        const auto qs = [](const std::string &s) { return QString::fromStdString(s); };
        if (json) {
            QJsonArray modules;
            for (const auto id : h.moduleIds)
                modules.append(int(id));
            const QJsonObject out{
                {QStringLiteral("peer"), link.client().peerName()},
                {QStringLiteral("robot_id"), qs(h.robotId)},
                {QStringLiteral("protocol_version"), int(h.protocolVersion)},
                {QStringLiteral("firmware"), qs(h.firmware)},
                {QStringLiteral("modules"), modules},
                {QStringLiteral("organism_name"), qs(h.organismName)},
                {QStringLiteral("organism_hash"), qs(h.organismHash)},
                {QStringLiteral("canonical_grid"), qs(h.canonicalGrid)},
                {QStringLiteral("state"), QLatin1String(robotStateName(RobotState(h.state)).data())},
                {QStringLiteral("gait_hash"), qs(h.gaitHash)},
                {QStringLiteral("heartbeat_timeout_ms"), double(h.heartbeatTimeoutMs)},
                {QStringLiteral("stream_buffer"), int(h.streamBuffer)},
                {QStringLiteral("robot_time_s"), double(h.robotTimeUs) * 1e-6},
            };
            std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        } else {
            std::printf("peer        %s\n", qPrintable(link.client().peerName()));
            std::printf("robot       %s (%s, protocol %d)\n", h.robotId.c_str(), h.firmware.c_str(),
                        int(h.protocolVersion));
            std::printf("organism    %s, %zu modules, %s\n", h.organismName.c_str(), h.moduleIds.size(),
                        h.organismHash.c_str());
            std::printf("state       %s\n", robotStateName(RobotState(h.state)).data());
            std::printf("gait        %s\n", h.gaitHash.empty() ? "none" : h.gaitHash.c_str());
            std::printf("watchdog    %u ms, stream buffer %d setpoints\n", h.heartbeatTimeoutMs, int(h.streamBuffer));
            std::fputs(h.canonicalGrid.c_str(), stdout);
            if (!h.canonicalGrid.empty() && h.canonicalGrid.back() != '\n')
                std::fputc('\n', stdout);
        }
        link.finish(Success);
    });
}

} // namespace loco::cli
