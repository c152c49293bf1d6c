// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialcommand.h"

#include "trialwindow.h"

#include "clisupport.h"
#include "exitcode.h"
#include "linkcommand.h"
#include "physicsoptions.h"
#include "poseoption.h"
#include "pushlibrary.h"
#include "qtstring.h"

#include "fitness/evaluation.h"
#include "gait/simconfigjson.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/trialrunner.h"
#include "organism/gridparser.h"

#include <QJsonArray>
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

// The switches a library trial saw, in gait time, naming the gait each chose.
QJsonArray switchesJson(const TrialRecord &r, const GaitLibrary &library)
{
    QJsonArray out;
    for (const GaitSwitched &g : r.switches) {
        QString gait = QString::fromLatin1(switchChoiceName(g.choice).data());
        if (g.choice == SwitchChoice::Entry && g.entryIndex < library.entries.size()) {
            const FailureScenario &s = library.entries[g.entryIndex].scenario;
            gait = QStringLiteral("entry %1 (%2)").arg(g.entryIndex).arg(s.isHealthy() ? QStringLiteral("healthy") : qs(s.toString()));
        }
        out.append(QJsonObject{{QStringLiteral("t"), double(g.robotTimeUs) * 1e-6 - r.startTime},
                               {QStringLiteral("robot_time"), double(g.robotTimeUs) * 1e-6},
                               {QStringLiteral("scenario"), qs(g.scenario)},
                               {QStringLiteral("choice"), QString::fromLatin1(switchChoiceName(g.choice).data())},
                               {QStringLiteral("entry"), g.choice == SwitchChoice::Entry ? QJsonValue(int(g.entryIndex)) : QJsonValue()},
                               {QStringLiteral("gait"), gait},
                               {QStringLiteral("note"), qs(g.note)}});
    }
    return out;
}

} // namespace

int runTrial(const QStringList &arguments)
{
    const QString verb = QStringLiteral("trial");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Run a gait on a robot and measure what it did by its tracker (docs/pose-source.md), beside what the "
        "studio's ODE simulator predicts for the same gait, physics and seconds."));
    parser.addPositionalArgument(QStringLiteral("gait"),
                                 QStringLiteral("Gait file, or gait library (JSON): a library runs from its healthy "
                                                "entry and the robot switches by its diagnosis."),
                                 QStringLiteral("GAIT|LIB"));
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
        {QStringLiteral("window"), QStringLiteral("Also measure the motion between these seconds of gait, e.g. 5:25\n"
                                                  "(the seconds after a module broke); repeatable."),
         QStringLiteral("FROM:TO")},
        {QStringLiteral("json"), QStringLiteral("Print a JSON object.")},
        {QStringLiteral("no-adapt"), QStringLiteral("Library: the robot keeps its starting gait whatever it diagnoses.")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1) {
        printUsageError(verb, QStringLiteral("usage: loco trial GAIT --to URL [--seconds S] [--pose-from URL] [--reset] "
                                             "[--sim-config F] [--window FROM:TO] [--json]"));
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
    // A library runs like a gait; the prediction is its starting (healthy) gait's.
    const auto read = loadGaitOrLibrary(gaitPath);
    if (!read)
        return BadInput;
    std::optional<GaitLibrary> library = read->library;
    std::optional<std::pair<Gait, QByteArray>> loaded = read->gait;
    if (library) {
        if (library->entries.empty() && !library->robust) {
            printUsageError(verb, QStringLiteral("%1: the library has no gait").arg(gaitPath));
            return BadInput;
        }
        loaded.emplace(TrialRunner::startingGait(*library), QByteArray());
    } else if (parser.isSet(QStringLiteral("no-adapt"))) {
        printUsageError(verb, QStringLiteral("--no-adapt is for a gait library"));
        return BadInput;
    }
    if (!loaded)
        return BadInput;
    const Gait &gait = loaded->first;
    const QByteArray &bytes = loaded->second;
    SimConfig config = gait.config;
    if (parser.isSet(QStringLiteral("sim-config")) && !loadSimConfigOption(parser.value(QStringLiteral("sim-config")), config))
        return BadInput;
    Gait measured = gait;
    measured.config = config; // the fitness counts module lengths of the physics predicted with
    if (library) {
        // The same for a library: its starting gait is the one the runner measures by.
        GaitLibraryEntry *healthy = nullptr;
        for (GaitLibraryEntry &e : library->entries)
            if (e.scenario.isHealthy())
                healthy = &e;
        (healthy ? healthy->gait : library->robust ? *library->robust : library->entries.front().gait).config = config;
    }
    TrialSettings settings;
    settings.seconds = seconds.value_or(gait.duration);
    std::vector<TrialWindow> windows;
    for (const QString &text : parser.values(QStringLiteral("window"))) {
        const auto window = parseTrialWindow(text, settings.seconds, verb);
        if (!window)
            return BadInput;
        windows.push_back(*window);
    }
    settings.requestReset = reset;
    settings.adapt = !parser.isSet(QStringLiteral("no-adapt"));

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
            QJsonObject out{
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
            out.insert(QStringLiteral("diagnosed"), diagnosedFaultsJson(r));
            if (!windows.empty()) {
                QJsonArray measured;
                for (const TrialWindow &window : windows)
                    measured.append(trialWindowJson(r, window));
                out.insert(QStringLiteral("windows"), measured);
            }
            if (library) {
                out.insert(QStringLiteral("library"), QJsonObject{{QStringLiteral("entries"), int(library->entries.size())},
                                                                  {QStringLiteral("robust"), library->robust.has_value()},
                                                                  {QStringLiteral("adapt"), settings.adapt}});
                out.insert(QStringLiteral("prediction_of"), QStringLiteral("the library's starting gait"));
                out.insert(QStringLiteral("switches"), switchesJson(r, *library));
            }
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
            if (library) {
                std::printf("library    %zu entries%s, adaptation %s; predicted: its starting gait\n",
                            library->entries.size(), library->robust ? " and a robust gait" : "",
                            settings.adapt ? "on" : "off");
                for (const QJsonValue &v : switchesJson(r, *library)) {
                    const QJsonObject o = v.toObject();
                    std::printf("switch     at %.3f s: diagnosed %s, plays %s\n", o.value(QStringLiteral("t")).toDouble(),
                                o.value(QStringLiteral("scenario")).toString().isEmpty()
                                    ? "healthy"
                                    : qPrintable(o.value(QStringLiteral("scenario")).toString()),
                                qPrintable(o.value(QStringLiteral("gait")).toString()));
                }
            }
            for (const TrialWindow &window : windows) {
                const QJsonObject w = trialWindowJson(r, window);
                if (w.contains(QStringLiteral("error")))
                    std::printf("window     %g..%g s: %s\n", window.from, window.to,
                                qPrintable(w.value(QStringLiteral("error")).toString()));
                else
                    std::printf("window     %g..%g s: dx %.4f m, dy %.4f m\n", window.from, window.to,
                                w.value(QStringLiteral("dx")).toDouble(), w.value(QStringLiteral("dy")).toDouble());
            }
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
        if (library)
            runner.runLibrary(*library, settings);
        else
            runner.run(bytes, measured, settings);
    });
}

} // namespace loco::cli
