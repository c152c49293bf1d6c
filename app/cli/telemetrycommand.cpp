// SPDX-License-Identifier: GPL-3.0-or-later
#include "telemetrycommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"

#include <QTimer>

#include <cstdio>
#include <map>
#include <sstream>

namespace loco::cli {

int runTelemetry(const QStringList &arguments)
{
    const QString verb = QStringLiteral("telemetry");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Record what a robot does: per module the commanded and actual hinge angle, its state and fault;\n"
        "a line whenever the robot's own diagnosis of a module changes."));
    LinkCommand::addOptions(parser, 10);
    parser.addOptions({
        {QStringLiteral("seconds"), QStringLiteral("Record this long (default 2)."), QStringLiteral("S")},
        {QStringLiteral("rate"), QStringLiteral("Samples per second, 1..100 (default 20)."), QStringLiteral("HZ")},
        {QStringLiteral("csv"), QStringLiteral("Write every sample as CSV."), QStringLiteral("FILE")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (!parser.positionalArguments().isEmpty()) {
        printUsageError(verb, QStringLiteral("usage: loco telemetry --to URL [--seconds S] [--csv FILE]"));
        return BadInput;
    }
    bool bad = false;
    const double seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad).value_or(2.0);
    const double rate = numberOption(parser, QStringLiteral("rate"), verb, bad).value_or(20.0);
    if (bad)
        return BadInput;
    if (!(seconds > 0 && seconds <= 3600) || !(rate >= 1 && rate <= 100)) {
        printUsageError(verb, QStringLiteral("--seconds must be in (0, 3600] and --rate in [1, 100]"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    RobotClient &client = link.client();
    std::ostringstream csv;
    csv << "robot_time_s,state,stop_reason,gait_time_s,module,commanded_rad,actual_rad,module_state,fault\n";
    long long samples = 0;
    double maxError = 0;
    QObject::connect(&client, &RobotClient::telemetryReceived, &client, [&](const Telemetry &t) {
        ++samples;
        for (const ModuleTelemetry &m : t.modules) {
            csv << double(t.robotTimeUs) * 1e-6 << ',' << robotStateName(RobotState(t.state)) << ','
                << stopReasonName(StopReason(t.stopReason)) << ',' << t.gaitTime << ',' << m.moduleId << ','
                << m.commanded << ',' << m.actual << ',' << (m.state ? "disabled" : "ok") << ','
                << moduleFaultName(ModuleFault(m.fault)) << '\n';
            maxError = std::max(maxError, double(std::abs(m.commanded - m.actual)));
        }
        if (!parser.isSet(QStringLiteral("csv"))) {
            std::printf("%9.3f %-9s", double(t.robotTimeUs) * 1e-6, robotStateName(RobotState(t.state)).data());
            for (const ModuleTelemetry &m : t.modules)
                std::printf(" %d:%+.3f/%+.3f%s", m.moduleId, m.commanded, m.actual,
                            m.fault ? moduleFaultName(ModuleFault(m.fault)).data() : "");
            std::printf("\n");
        }
    });
    // The robot's own diagnosis: a line when a module's changes, not every
    // repetition (it comes again once a second).
    std::map<std::uint16_t, DiagnosedModule> diagnosed;
    QObject::connect(&client, &RobotClient::diagnosisReceived, &client, [&](const Diagnosis &d) {
        std::map<std::uint16_t, DiagnosedModule> now;
        for (const DiagnosedModule &m : d.modules)
            now[m.moduleId] = m;
        for (const auto &[id, m] : now) {
            const auto was = diagnosed.find(id);
            if (was == diagnosed.end() || !(was->second == m))
                std::printf("diagnosis: %s\n", describeDiagnosedModule(m).c_str());
        }
        for (const auto &[id, m] : diagnosed)
            if (!now.count(id))
                std::printf("diagnosis: module %u healthy again at %.2f s\n", unsigned(id), double(d.robotTimeUs) * 1e-6);
        std::fflush(stdout);
        diagnosed = std::move(now);
    });
    QObject::connect(&client, &RobotClient::commandNacked, &client, [&](MessageType, NackReason, const QString &m) {
        link.fail(QStringLiteral("%1 refused telemetry: %2").arg(client.peerName(), m), RuntimeFailure);
    });
    QTimer done;
    done.setSingleShot(true);
    QObject::connect(&done, &QTimer::timeout, &client, [&] {
        client.requestTelemetry(0);
        if (parser.isSet(QStringLiteral("csv")) && !writeTextFile(parser.value(QStringLiteral("csv")), csv.str())) {
            link.fail(QStringLiteral("%1: cannot write").arg(parser.value(QStringLiteral("csv"))), RuntimeFailure);
            return;
        }
        std::fprintf(stderr, "%lld telemetry samples from %s in %.3g s (largest command-angle gap %.3f rad)\n",
                     samples, qPrintable(client.peerName()), seconds, maxError);
        if (samples == 0)
            link.fail(QStringLiteral("%1 sent no telemetry").arg(client.peerName()), RuntimeFailure);
        else
            link.finish(Success);
    });
    return link.run([&] {
        link.disarmDeadline();
        client.requestTelemetry(static_cast<int>(rate));
        done.start(static_cast<int>(seconds * 1000));
    });
}

} // namespace loco::cli
