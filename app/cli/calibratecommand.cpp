// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibratecommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"
#include "physicsoptions.h"

#include "calibration/calibrationfile.h"
#include "calibration/calibrationfit.h"
#include "calibration/probeset.h"
#include "hardware/calibrationstreamer.h"
#include "hardware/posesource.h"
#include "organism/gridparser.h"

#include <QJsonDocument>

#include <cstdio>

namespace loco::cli {

namespace {

struct FitRequest
{
    SimConfig base;
    FitSettings settings;
    QString out;
    bool json = false;
    bool sensitivity = false;
};

void printSensitivity(const Organism &organism, const CalibrationRecording &recording, const SimConfig &base)
{
    std::printf("sensitivity: cost change for -20 %% / +20 %% of each value (rad of joint RMS)\n");
    for (const SensitivityRow &row : calibrationSensitivity(organism, recording, base))
        std::printf("  %-18s %+.5f %+.5f\n", row.name.c_str(), row.costLower, row.costHigher);
}

// Fits, writes the physics file and prints the report; the exit code.
int fitAndWrite(const QString &verb, const Organism &organism, const CalibrationRecording &recording,
                const FitRequest &request)
{
    for (const TelemetryGap &gap : telemetryGaps(recording))
        std::fprintf(stderr,
                     "loco calibrate: warning: probe %s has no telemetry for %.2f s from %.2f s (frames lost, or a "
                     "robot that fell behind its clock); its replay holds the last command there and the fit may be "
                     "off\n",
                     gap.probe.c_str(), gap.seconds, gap.from);
    if (request.sensitivity)
        printSensitivity(organism, recording, request.base);
    const auto fit = fitCalibration(organism, recording, request.base, request.settings);
    if (!fit) {
        printUsageError(verb, QString::fromStdString(fit.error().message));
        return RuntimeFailure;
    }
    const QJsonObject file = calibrationFileJson(*fit, recording);
    if (!writeTextFile(request.out, QJsonDocument(file).toJson(QJsonDocument::Indented).toStdString())) {
        printUsageError(verb, QStringLiteral("%1: cannot write").arg(request.out));
        return RuntimeFailure;
    }
    if (request.json)
        std::printf("%s", QJsonDocument(file.value(QStringLiteral("calibration")).toObject())
                              .toJson(QJsonDocument::Indented)
                              .constData());
    else
        std::printf("%swrote %s\n", calibrationReportText(*fit, recording).c_str(), qPrintable(request.out));
    return Success;
}

} // namespace

int runCalibrate(const QStringList &arguments)
{
    const QString verb = QStringLiteral("calibrate");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Calibrate the simulator on a robot: stream probe motions, record its telemetry, fit the physics "
        "(docs/calibration.md) and write them as a physics file every verb takes with --sim-config."));
    LinkCommand::addOptions(parser, 10);
    parser.addOptions(physicsOptions());
    parser.addOptions({
        {QStringLiteral("out"), QStringLiteral("Write the calibrated physics here."), QStringLiteral("CAL.json")},
        {QStringLiteral("json"), QStringLiteral("Print the fit report as JSON.")},
        {QStringLiteral("recording"), QStringLiteral("Also save what was recorded."), QStringLiteral("FILE")},
        {QStringLiteral("from-recording"), QStringLiteral("Fit a saved recording instead of a robot (needs --robot)."),
         QStringLiteral("FILE")},
        {QStringLiteral("robot"), QStringLiteral("The organism of --from-recording."), QStringLiteral("GRID")},
        {QStringLiteral("quick"), QStringLiteral("Short probes (30 s on snake5 instead of 87 s).")},
        {QStringLiteral("method"), QStringLiteral("Optimiser: sbplx (default), bobyqa or cmaes."), QStringLiteral("M")},
        {QStringLiteral("max-evaluations"), QStringLiteral("Simulations of the recording the fit may use (default 200)."),
         QStringLiteral("N")},
        {QStringLiteral("fit"), QStringLiteral("Comma-separated physics keys to fit (default in docs/calibration.md)."),
         QStringLiteral("KEYS")},
        {QStringLiteral("sensitivity"), QStringLiteral("Print each value's ±20 % cost change first.")},
        {QStringLiteral("pose-from"),
         QStringLiteral("Where the robot is (tcp://HOST:PORT or udp://HOST:PORT, docs/pose-source.md): "
                        "the whole-body probes' displacement is fitted too, friction with it."),
         QStringLiteral("SOURCE")},
        {QStringLiteral("reset"), QStringLiteral("Ask the robot back to its rest pose before the probes (loco-robotd --allow-reset).")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    const QString usage = QStringLiteral(
        "usage: loco calibrate --to URL --out CAL.json [--json] [--recording FILE] | "
        "--from-recording FILE --robot GRID --out CAL.json");
    const bool offline = parser.isSet(QStringLiteral("from-recording"));
    if (!parser.positionalArguments().isEmpty() || !parser.isSet(QStringLiteral("out"))
        || offline == parser.isSet(QStringLiteral("to")) || (offline && !parser.isSet(QStringLiteral("robot")))) {
        printUsageError(verb, usage);
        return BadInput;
    }
    if (offline && (parser.isSet(QStringLiteral("pose-from")) || parser.isSet(QStringLiteral("reset")))) {
        printUsageError(verb, QStringLiteral("--pose-from and --reset are for a robot (--to), not --from-recording"));
        return BadInput;
    }
    FitRequest request;
    request.out = parser.value(QStringLiteral("out"));
    request.json = parser.isSet(QStringLiteral("json"));
    request.sensitivity = parser.isSet(QStringLiteral("sensitivity"));
    FitnessWeights weights;
    if (!applyPhysicsOptions(parser, verb, request.base, weights))
        return BadInput;
    if (parser.isSet(QStringLiteral("method"))) {
        const auto method = fitMethodFromName(parser.value(QStringLiteral("method")).toStdString());
        if (!method) {
            printUsageError(verb, QStringLiteral("--method must be sbplx, bobyqa or cmaes"));
            return BadInput;
        }
        request.settings.method = *method;
    }
    bool bad = false;
    if (auto n = numberOption(parser, QStringLiteral("max-evaluations"), verb, bad)) {
        if (!(*n >= 1 && *n <= 100000)) {
            printUsageError(verb, QStringLiteral("--max-evaluations must be in [1, 100000]"));
            return BadInput;
        }
        request.settings.maxEvaluations = static_cast<int>(*n);
    }
    if (bad)
        return BadInput;
    if (parser.isSet(QStringLiteral("fit"))) {
        for (const QString &key : parser.value(QStringLiteral("fit")).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            const SimConfigField *field = simConfigField(key.toStdString());
            if (!field || !field->member) {
                printUsageError(verb, QStringLiteral("--fit: \"%1\" is not a physics setting a calibration can fit").arg(key));
                return BadInput;
            }
            request.settings.parameters.push_back(key.toStdString());
        }
    }

    if (offline) {
        const auto organism = loadOrganism(parser.value(QStringLiteral("robot")));
        if (!organism)
            return BadInput;
        const auto recording =
            loadCalibrationRecording(parser.value(QStringLiteral("from-recording")), organism->contentHash());
        if (!recording) {
            printError(recording.error());
            return BadInput;
        }
        return fitAndWrite(verb, *organism, *recording, request);
    }

    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    RobotClient &client = link.client();
    CalibrationStreamer streamer;
    std::unique_ptr<PoseSource> poses;
    if (parser.isSet(QStringLiteral("pose-from"))) {
        auto made = makePoseSource(parser.value(QStringLiteral("pose-from")));
        if (!made) {
            printUsageError(verb, QStringLiteral("--pose-from: %1").arg(QString::fromStdString(made.error().message)));
            return BadInput;
        }
        poses = std::move(*made);
        streamer.setPoseSource(poses.get());
    }
    const bool reset = parser.isSet(QStringLiteral("reset"));
    std::optional<Organism> organism;
    int lastPercent = -1;
    QObject::connect(&streamer, &CalibrationStreamer::progress, &streamer, [&](double done, double total) {
        const int percent = static_cast<int>(100 * done / total);
        if (percent / 10 != lastPercent / 10 && !request.json)
            std::fprintf(stderr, "probing %s: %d %%\n", qPrintable(client.peerName()), percent);
        lastPercent = percent;
    });
    QObject::connect(&streamer, &CalibrationStreamer::failed, &streamer,
                     [&](const QString &message) { link.fail(message, RuntimeFailure); });
    QObject::connect(&streamer, &CalibrationStreamer::finished, &streamer, [&](const CalibrationRecording &r) {
        if (parser.isSet(QStringLiteral("recording"))) {
            if (auto saved = saveCalibrationRecording(r, parser.value(QStringLiteral("recording"))); !saved) {
                link.fail(QStringLiteral("%1: cannot write: %2")
                              .arg(parser.value(QStringLiteral("recording")),
                                   QString::fromStdString(saved.error().message)),
                          RuntimeFailure);
                return;
            }
        }
        link.finish(fitAndWrite(verb, *organism, r, request));
    });
    return link.run([&] {
        const Hello &hello = client.hello();
        GridParseResult grid = parseGrid(hello.canonicalGrid, hello.organismName + ".grid");
        if (!grid.ok()) {
            link.fail(QStringLiteral("%1 reported an organism this program cannot read").arg(client.peerName()),
                      RuntimeFailure);
            return;
        }
        organism = grid.organism;
        link.disarmDeadline();
        if (poses)
            poses->open();
        if (reset)
            client.requestReset(); // queued: acknowledged before the streaming start
        const auto length = parser.isSet(QStringLiteral("quick")) ? ProbeLength::Quick : ProbeLength::Full;
        streamer.start(&client, *organism, calibrationProbes(organism->moduleCount(), request.base.dt, length),
                       client.peerName());
    });
}

} // namespace loco::cli
