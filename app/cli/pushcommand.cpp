// SPDX-License-Identifier: GPL-3.0-or-later
#include "pushcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"
#include "pushlibrary.h"

#include "gait/gait.h"
#include "hardware/setpointstreamer.h"

#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

namespace loco::cli {

namespace {

// What the stream and the telemetry showed, printed when the robot stops.
struct RunSummary
{
    long long samples = 0;   // telemetry while moving
    double largestAngle = 0; // |actual|, rad
    double largestGap = 0;   // |commanded - actual|, rad
    std::uint32_t underruns = 0;

    void note(const Telemetry &t)
    {
        underruns = t.streamUnderruns;
        if (RobotState(t.state) != RobotState::Running && RobotState(t.state) != RobotState::Streaming)
            return;
        ++samples;
        for (const ModuleTelemetry &m : t.modules) {
            largestAngle = std::max(largestAngle, double(std::abs(m.actual)));
            largestGap = std::max(largestGap, double(std::abs(m.commanded - m.actual)));
        }
    }

    void printStream(const SetpointStreamer &streamer, const QString &peer) const
    {
        const std::vector<double> &intervals = streamer.sendIntervalsMs();
        if (intervals.empty())
            return;
        double sum = 0, sq = 0, worst = 0;
        for (const double v : intervals) {
            sum += v;
            sq += v * v;
            worst = std::max(worst, v);
        }
        const double n = double(intervals.size());
        const double mean = sum / n;
        const double sd = std::sqrt(std::max(0.0, sq / n - mean * mean));
        std::printf("streamed %lld setpoints to %s: asked %.0f Hz, sent %.1f Hz, interval mean %.3f ms, sd %.3f ms, "
                    "max %.3f ms; robot buffer underruns %u\n",
                    streamer.setpointsSent(), qPrintable(peer), streamer.rateHz(), 1000.0 / mean, mean, sd, worst,
                    underruns);
    }

    void printTelemetry() const
    {
        std::printf("telemetry while moving: %lld samples, largest |actual| %.3f rad, largest command-angle gap "
                    "%.3f rad\n",
                    samples, largestAngle, largestGap);
    }
};

} // namespace

int runPush(const QStringList &arguments)
{
    const QString verb = QStringLiteral("push");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Upload a gait to a robot (verified by SHA-256 before the robot accepts it) and optionally run it: sine "
        "gaits run on the modules' own oscillators, coupled CPGs are integrated here and streamed as setpoints. A gait "
        "library (loco library) goes as one signed bundle; the robot then switches by itself to the gait of the "
        "failure it diagnoses."));
    parser.addPositionalArgument(QStringLiteral("gait"), QStringLiteral("Gait file or gait library (JSON)."),
                                 QStringLiteral("GAIT|LIB"));
    LinkCommand::addOptions(parser, 10);
    parser.addOptions({
        {QStringLiteral("start"), QStringLiteral("Run the gait after the upload, then stop it.")},
        {QStringLiteral("seconds"), QStringLiteral("How long to run it (default: the gait's duration)."),
         QStringLiteral("S")},
        {QStringLiteral("stream"), QStringLiteral("Stream setpoints even for a sine gait.")},
        {QStringLiteral("rate"), QStringLiteral("Setpoint rate when streaming, 1..500 Hz (default 50)."),
         QStringLiteral("HZ")},
        {QStringLiteral("no-adapt"), QStringLiteral("Library: the robot keeps its gait whatever it diagnoses.")},
        {QStringLiteral("detach"),
         QStringLiteral("Library with --start: start it detached and leave; the robot walks on without the studio "
                        "until stopped.")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1) {
        printUsageError(verb, QStringLiteral("usage: loco push GAIT --to URL [--start] [--timeout S]"));
        return BadInput;
    }
    bool bad = false;
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    const double rate = numberOption(parser, QStringLiteral("rate"), verb, bad).value_or(50.0);
    if (bad)
        return BadInput;
    if ((seconds && !(*seconds > 0 && *seconds <= 3600)) || !(rate >= 1 && rate <= 500)) {
        printUsageError(verb, QStringLiteral("--seconds must be in (0, 3600] and --rate in [1, 500]"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;

    const QString gaitPath = parser.positionalArguments().front();
    const auto read = loadGaitOrLibrary(gaitPath);
    if (!read)
        return BadInput;
    if (read->library) {
        const GaitLibrary &library = *read->library;
        LibraryPushOptions options;
        options.start = parser.isSet(QStringLiteral("start"));
        options.detach = parser.isSet(QStringLiteral("detach"));
        options.adapt = !parser.isSet(QStringLiteral("no-adapt"));
        const GaitLibraryEntry *healthy = library.find(FailureScenario{});
        options.seconds = seconds.value_or(healthy ? healthy->gait.duration : 10.0);
        if (parser.isSet(QStringLiteral("stream"))) {
            printUsageError(verb, QStringLiteral("a library runs on the robot's own oscillators; --stream is for a gait"));
            return BadInput;
        }
        return pushLibraryCommand(link, gaitPath, library, options);
    }
    if (parser.isSet(QStringLiteral("detach")) || parser.isSet(QStringLiteral("no-adapt"))) {
        printUsageError(verb, QStringLiteral("--detach and --no-adapt are for a gait library"));
        return BadInput;
    }
    const auto &loaded = read->gait;
    const Gait *gait = &loaded->first;
    const QByteArray &bytes = loaded->second;
    const bool run = parser.isSet(QStringLiteral("start"));
    const bool stream = parser.isSet(QStringLiteral("stream")) || gait->kind != CpgKind::Sine;
    const double runSeconds = seconds.value_or(gait->duration);

    RobotClient &client = link.client();
    QElapsedTimer uploadClock;
    SetpointStreamer streamer;
    QTimer runTimer;
    runTimer.setSingleShot(true);
    RunSummary summary;
    bool stopping = false;

    auto stopRobot = [&] {
        stopping = true;
        streamer.stop();
        client.stop();
    };
    QObject::connect(&client, &RobotClient::uploadFinished, &client, [&](const QString &hash) {
        std::printf("pushed %s (%lld bytes, sha256 %s) to %s in %.1f ms; the robot verified and committed it\n",
                    qPrintable(gaitPath), static_cast<long long>(bytes.size()), qPrintable(hash),
                    qPrintable(client.peerName()), double(uploadClock.nsecsElapsed()) * 1e-6);
        std::fflush(stdout);
        if (!run) {
            link.finish(Success);
            return;
        }
        if (stream) {
            streamer.prepare(&client, *gait, rate);
            client.requestTelemetry(gait->kind == CpgKind::FbNonlinear ? 50 : 10);
            client.start(StartMode::Streaming, 0, streamer.periodUs());
        } else {
            client.requestTelemetry(10);
            client.start(StartMode::Oscillators, 200);
        }
    });
    QObject::connect(&client, &RobotClient::uploadFailed, &client, [&](const QString &message, bool refused) {
        link.fail(QStringLiteral("upload of %1 failed: %2").arg(gaitPath, message), refused ? BadInput : RuntimeFailure);
    });
    QObject::connect(&client, &RobotClient::telemetryReceived, &client, [&](const Telemetry &t) {
        if (!stopping && RobotState(t.state) == RobotState::EStopped) {
            streamer.stop();
            link.fail(QStringLiteral("%1: emergency stop active; the gait was aborted").arg(client.peerName()),
                      RuntimeFailure);
            return;
        }
        summary.note(t);
        streamer.noteTelemetry(t);
    });
    QObject::connect(&client, &RobotClient::commandAcked, &client, [&](MessageType type) {
        if (type == MessageType::Start) {
            link.disarmDeadline();
            std::printf("started on %s (%s) for %.3g s\n", qPrintable(client.peerName()),
                        stream ? "streaming" : "on-board oscillators", runSeconds);
            std::fflush(stdout);
            runTimer.start(static_cast<int>(runSeconds * 1000) + (stream ? 0 : 200));
            if (stream)
                streamer.start();
        } else if (type == MessageType::Stop && stopping) {
            summary.printStream(streamer, client.peerName());
            summary.printTelemetry();
            std::printf("stopped: %s acknowledged the stop\n", qPrintable(client.peerName()));
            link.finish(Success);
        }
    });
    QObject::connect(&client, &RobotClient::commandNacked, &client,
                     [&](MessageType type, NackReason, const QString &message) {
                         if (type == MessageType::TelemetryRequest)
                             return;
                         link.fail(QStringLiteral("%1 refused %2: %3")
                                       .arg(client.peerName(), QLatin1String(messageTypeName(type)), message),
                                   RuntimeFailure);
                     });
    QObject::connect(&runTimer, &QTimer::timeout, &client, stopRobot);
    return link.run([&] {
        if (client.hello().organismHash != gait->organismHash)
            std::fprintf(stderr,
                         "loco push: warning: %s is for organism %s, %s is %s %s; the robot will refuse it\n",
                         qPrintable(gaitPath), gait->organismHash.substr(0, 12).c_str(),
                         qPrintable(client.peerName()), client.hello().organismName.c_str(),
                         client.hello().organismHash.substr(0, 12).c_str());
        uploadClock.start();
        client.uploadGait(bytes);
    });
}

} // namespace loco::cli
