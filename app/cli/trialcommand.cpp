// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "gaitbytes.h"
#include "linkcommand.h"
#include "physicsoptions.h"
#include "poseoption.h"
#include "qtstring.h"

#include "fitness/evaluation.h"
#include "gait/simconfigjson.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/trialrunner.h"
#include "organism/gridparser.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QSocketNotifier>

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace loco::cli {

namespace {

// Below this the simulator predicts no forward motion, and a ratio means nothing.
constexpr double kRatioFloor = 1e-4; // m

QJsonObject motionJson(double dx, double dy, double dheading, double fitness)
{
    return QJsonObject{{QStringLiteral("dx"), dx},
                       {QStringLiteral("dy"), dy},
                       {QStringLiteral("dheading"), dheading},
                       {QStringLiteral("fitness"), fitness}};
}

} // namespace

int runTrial(const QStringList &arguments)
{
    const QString verb = QStringLiteral("trial");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Run a gait on a robot and measure what it did by its tracker (docs/pose-source.md), beside what the "
        "studio's ODE simulator predicts for the same gait, physics and seconds."));
    parser.addPositionalArgument(QStringLiteral("gait"), QStringLiteral("Gait file (JSON)."), QStringLiteral("GAIT"));
    LinkCommand::addOptions(parser, 10);
    parser.addOptions({
        {QStringLiteral("seconds"), QStringLiteral("Seconds of gait (default: the gait's duration)."), QStringLiteral("S")},
        {QStringLiteral("pose-from"), QStringLiteral("The tracker: tcp://HOST:PORT or udp://HOST:PORT (default: TCP on the\n"
                                                     "robot's host, its link port + 1)."),
         QStringLiteral("URL")},
        {QStringLiteral("reset"), QStringLiteral("Put the robot back by a reset request (robots started with\n"
                                                 "--allow-reset) instead of by hand.")},
        {QStringLiteral("sim-config"), QStringLiteral("Physics of the prediction (a JSON SimConfig; default: the gait's\n"
                                                      "sim_config)."),
         QStringLiteral("FILE")},
        {QStringLiteral("json"), QStringLiteral("Print a JSON object.")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1) {
        printUsageError(verb, QStringLiteral("usage: loco trial GAIT --to URL [--seconds S] [--pose-from URL] [--reset] "
                                             "[--sim-config F] [--json]"));
        return BadInput;
    }
    bool bad = false;
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    if (bad)
        return BadInput;
    if (seconds && !(*seconds > 0 && *seconds <= 3600)) {
        printUsageError(verb, QStringLiteral("--seconds must be in (0, 3600]"));
        return BadInput;
    }
    LinkCommand link(verb, parser);
    if (!link.readOptions())
        return BadInput;
    const auto poseUrl = poseSourceUrl(parser, verb);
    if (!poseUrl)
        return BadInput;
    const bool reset = parser.isSet(QStringLiteral("reset"));
    const bool terminal = isatty(STDIN_FILENO) == 1;
    if (!reset && !terminal) {
        printUsageError(verb, QStringLiteral("no terminal to confirm that the robot is back on its start mark; run it "
                                             "from a terminal, or pass --reset for a robot started with --allow-reset"));
        return BadInput;
    }
    const QString gaitPath = parser.positionalArguments().front();
    auto loaded = loadGaitAndBytes(gaitPath);
    if (!loaded)
        return BadInput;
    const Gait &gait = loaded->first;
    const QByteArray &bytes = loaded->second;
    SimConfig config = gait.config;
    if (parser.isSet(QStringLiteral("sim-config")) && !loadSimConfigOption(parser.value(QStringLiteral("sim-config")), config))
        return BadInput;
    Gait measured = gait;
    measured.config = config; // the fitness counts module lengths of the physics predicted with
    TrialSettings settings;
    settings.seconds = seconds.value_or(gait.duration);
    settings.requestReset = reset;

    auto made = makePoseSource(*poseUrl);
    if (!made) {
        printUsageError(verb, QStringLiteral("--pose-from %1").arg(qs(made.error().message)));
        return BadInput;
    }
    std::unique_ptr<PoseSource> poses = std::move(*made);
    RobotClient &client = link.client();
    TrialRunner runner(client, *poses);
    const bool json = parser.isSet(QStringLiteral("json"));
    std::unique_ptr<QSocketNotifier> enter;

    QObject::connect(&runner, &TrialRunner::putBackNeeded, &client, [&] {
        std::fprintf(stderr, "loco trial: put the robot on its start mark, then press Enter ");
        std::fflush(stderr);
        enter = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(enter.get(), &QSocketNotifier::activated, &client, [&] {
            char line[256];
            const ssize_t n = ::read(STDIN_FILENO, line, sizeof line);
            enter->setEnabled(false);
            if (n <= 0)
                return link.fail(QStringLiteral("no confirmation (end of input); nothing ran"), RuntimeFailure);
            runner.confirmPutBack();
        });
    });
    QObject::connect(&runner, &TrialRunner::trialFailed, &client,
                     [&](const QString &message) { link.fail(message, RuntimeFailure); });
    QObject::connect(&runner, &TrialRunner::trialFinished, &client, [&](const TrialRecord &r) {
        // The prediction: the studio's simulator on the robot's organism (its hello), same gait, physics and seconds.
        auto grid = parseGrid(client.hello().canonicalGrid, "hello of " + client.peerName().toStdString());
        if (!grid.ok())
            return link.fail(QStringLiteral("%1 sent a robot the simulator cannot build: %2")
                                 .arg(client.peerName(), qs(grid.errors.front().toString())),
                             RuntimeFailure);
        const Simulator simulator(grid.organism, config);
        const Evaluation predicted = evaluate(simulator, gait.kind, gait.parameters,
                                              EvaluationSettings{gait.task, gait.weights, settings.seconds});
        const bool hasRatio = std::fabs(predicted.motion.dx) >= kRatioFloor;
        const double ratio = hasRatio ? r.motion.dx / predicted.motion.dx : 0.0;
        if (json) {
            const QJsonObject out{
                {QStringLiteral("robot"), motionJson(r.motion.dx, r.motion.dy, r.motion.dheading, r.fitness)},
                {QStringLiteral("predicted"), motionJson(predicted.motion.dx, predicted.motion.dy,
                                                         predicted.motion.dheading, predicted.fitness)},
                {QStringLiteral("predicted_unstable"), predicted.sim.unstable},
                {QStringLiteral("ratio"), hasRatio ? QJsonValue(ratio) : QJsonValue()},
                {QStringLiteral("robot_id"), r.robotId},
                {QStringLiteral("firmware"), r.firmware},
                {QStringLiteral("link"), r.peer},
                {QStringLiteral("gait"), gaitPath},
                {QStringLiteral("gait_hash"), r.gaitHash},
                {QStringLiteral("uploaded"), r.uploaded},
                {QStringLiteral("pose_source"), r.poseSource},
                {QStringLiteral("pose_samples"), double(r.motion.samples)},
                {QStringLiteral("telemetry_samples"), double(r.telemetry.size())},
                {QStringLiteral("seconds"), r.seconds},
                {QStringLiteral("put_back"), r.reset ? QStringLiteral("reset-request") : QStringLiteral("by-hand")},
                {QStringLiteral("task"), qs(taskName(gait.task))},
                {QStringLiteral("weights"),
                 QJsonObject{{QStringLiteral("a"), gait.weights.a}, {QStringLiteral("b"), gait.weights.b}}},
                {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
                {QStringLiteral("sim_config"), simConfigToJson(config)},
                {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
            };
            std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        } else {
            std::printf("robot      %s, %s, at %s\n", qPrintable(r.robotId), qPrintable(r.firmware), qPrintable(r.peer));
            std::printf("gait       %s (sha256 %s%s), %.3g s, put back %s\n", qPrintable(gaitPath),
                        qPrintable(r.gaitHash.left(12)), r.uploaded ? ", uploaded" : ", already on the robot",
                        r.seconds, r.reset ? "by a reset request" : "by hand");
            std::printf("poses      %zu samples from %s\n", r.motion.samples, qPrintable(r.poseSource));
            std::printf("robot      dx %.4f m, dy %.4f m, dheading %.4f rad, fitness %.4f\n", r.motion.dx, r.motion.dy,
                        r.motion.dheading, r.fitness);
            std::printf("predicted  dx %.4f m, dy %.4f m, dheading %.4f rad, fitness %.4f (ODE simulator%s)\n",
                        predicted.motion.dx, predicted.motion.dy, predicted.motion.dheading, predicted.fitness,
                        predicted.sim.unstable ? ", unstable" : "");
            if (hasRatio)
                std::printf("ratio      %.3f (robot dx / predicted dx)\n", ratio);
            else
                std::printf("ratio      none: the simulator predicts no forward motion\n");
        }
        std::fflush(stdout);
        link.finish(Success);
    });
    return link.run([&] {
        if (client.hello().organismHash != gait.organismHash)
            return link.fail(QStringLiteral("%1 is for organism %2, %3 is %4 %5")
                                 .arg(gaitPath, qs(gait.organismHash.substr(0, 12)), client.peerName(),
                                      qs(client.hello().organismName), qs(client.hello().organismHash.substr(0, 12))),
                             BadInput);
        // The trial's own limits (a pose each second, its seconds plus slack) bound it from here.
        link.disarmDeadline();
        runner.run(bytes, measured, settings);
    });
}

} // namespace loco::cli
