// SPDX-License-Identifier: GPL-3.0-or-later
#include "refinecommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "interruption.h"
#include "linkcommand.h"
#include "poseoption.h"

#include "gait/gait.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/robotprofile.h"
#include "hardware/trialrunner.h"
#include "qtstring.h"
#include "refine/planttrial.h"
#include "refine/refinement.h"
#include "refine/robotrefinement.h"
#include "../robotd/plantfactory.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSocketNotifier>
#include <QTimer>

#include <cmath>
#include <functional>
#include <cstdio>
#include <memory>
#include <optional>
#include <unistd.h>

namespace loco::cli {

namespace {

QString utcNow()
{
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
}

// The trial function of --emulate: the daemon's robot stepped in process.
struct Emulator
{
    std::unique_ptr<RobotPlant> plant;
    PlantTrialSettings settings;
    std::string name;    // as records and gaits name the robot
};

std::optional<Emulator> makeEmulator(const QCommandLineParser &parser, const Gait &gait, double seconds,
                                     const QString &verb)
{
    const QString engineName = parser.value(QStringLiteral("emulate"));
    const std::optional<Engine> engine = engineFromName(engineName.toStdString());
    if (!engine || !engineAvailable(*engine)) {
        printUsageError(verb, QStringLiteral("--emulate must be ode%1, got '%2'")
                                  .arg(engineAvailable(Engine::Mujoco) ? QStringLiteral(" or mujoco") : QString(),
                                       engineName));
        return std::nullopt;
    }
    if (!parser.isSet(QStringLiteral("robot"))) {
        printUsageError(verb, QStringLiteral("--emulate needs --robot FILE: the robot the gait was made for"));
        return std::nullopt;
    }
    const std::optional<Organism> organism = loadOrganism(parser.value(QStringLiteral("robot")));
    if (!organism)
        return std::nullopt;
    if (Result<void> fits = checkGaitMatches(gait, *organism, parser.positionalArguments().front().toStdString());
        !fits) {
        printError(fits.error());
        return std::nullopt;
    }
    std::optional<RobotProfile> profile;
    if (parser.isSet(QStringLiteral("profile"))) {
        Result<RobotProfile> loaded =
            loadRobotProfile(parser.value(QStringLiteral("profile")).toStdString(), organism->moduleCount());
        if (!loaded) {
            printError(loaded.error());
            return std::nullopt;
        }
        profile = std::move(loaded).value();
    }
    Result<std::unique_ptr<RobotPlant>> plant = makePlant(*engine, *organism, profile);
    if (!plant) {
        printError(plant.error());
        return std::nullopt;
    }
    Emulator e;
    e.plant = std::move(plant).value();
    const SimConfig config = profile ? profile->config : SimConfig{};
    e.settings = PlantTrialSettings{seconds, config.settleTime, gait.task, gait.weights, config.moduleSize};
    e.name = "emulate " + engineName.toStdString() + (profile ? " profile " + profile->name : std::string());
    return e;
}

std::optional<RefineSettings> readSettings(const QCommandLineParser &parser, const QString &verb)
{
    RefineSettings s;
    bool bad = false;
    const auto trials = numberOption(parser, QStringLiteral("trials"), verb, bad);
    const auto step = numberOption(parser, QStringLiteral("step"), verb, bad);
    if (bad)
        return std::nullopt;
    if (trials && !(*trials >= 2 && *trials <= 1000 && *trials == std::floor(*trials))) {
        printUsageError(verb, QStringLiteral("--trials must be a whole number in [2, 1000]"));
        return std::nullopt;
    }
    s.trials = trials ? int(*trials) : 20;
    if (step && !(*step > 0 && *step <= 0.5)) {
        printUsageError(verb, QStringLiteral("--step must be in (0, 0.5] (a fraction of each parameter's range)"));
        return std::nullopt;
    }
    s.step = step.value_or(0.1);
    const QString method = parser.value(QStringLiteral("method"));
    const auto m = refineMethodFromName(method.toStdString());
    if (!m) {
        printUsageError(verb, QStringLiteral("--method must be cmaes, bobyqa or lipo, got '%1'").arg(method));
        return std::nullopt;
    }
    s.method = *m;
    const QString set = parser.value(QStringLiteral("parameters"));
    const auto p = parameterSetFromName(set.toStdString());
    if (!p) {
        printUsageError(verb, QStringLiteral("--parameters must be all or shared-frequency, got '%1'").arg(set));
        return std::nullopt;
    }
    s.parameters = *p;
    bool seedOk = false;
    s.seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk) {
        printUsageError(verb, QStringLiteral("--seed must be a whole number >= 0"));
        return std::nullopt;
    }
    return s;
}

QJsonObject summaryJson(const Refinement &r, const QString &out, const QString &record, bool interrupted)
{
    QJsonArray fitness;
    for (double f : r.fitnessHistory())
        fitness.append(f);
    return QJsonObject{
        {QStringLiteral("method"), qs(refineMethodName(r.settings().method))},
        {QStringLiteral("parameters"), qs(parameterSetName(r.settings().parameters))},
        {QStringLiteral("seed"), QString::number(r.settings().seed)},
        {QStringLiteral("trials"), r.trialsDone()},
        {QStringLiteral("fitness"), fitness},
        {QStringLiteral("start_fitness"), r.fitnessHistory().empty() ? QJsonValue() : r.fitnessHistory().front()},
        {QStringLiteral("best_trial"), r.bestTrial()},
        {QStringLiteral("best_fitness"), r.bestFitness() ? QJsonValue(*r.bestFitness()) : QJsonValue()},
        {QStringLiteral("out"), out},
        {QStringLiteral("record"), record},
        {QStringLiteral("interrupted"), interrupted},
    };
}


// The trials on a robot: TrialRunner through RobotRefinement on the link's
// event loop. Ctrl-C stops after the trial under way, which is recorded.
int runOnRobot(LinkCommand &link, const QString &poseUrl, bool reset, Refinement &refinement,
               RefinementRecord &record, const Gait &gait, double seconds,
               const std::function<void(double, double, bool)> &printTrial, bool &interrupted)
{
    auto made = makePoseSource(poseUrl);
    if (!made) {
        printUsageError(link.verb(), QStringLiteral("--pose-from %1").arg(qs(made.error().message)));
        return BadInput;
    }
    std::unique_ptr<PoseSource> poses = std::move(made).value();
    RobotClient &client = link.client();
    TrialRunner runner(client, *poses);
    TrialSettings settings;
    settings.seconds = seconds;
    settings.requestReset = reset;
    RobotRefinement run(refinement, record, runner, gait, settings);
    std::unique_ptr<QSocketNotifier> enter;
    QObject::connect(&runner, &TrialRunner::putBackNeeded, &client, [&] {
        std::fprintf(stderr, "loco refine: trial %d: put the robot on its start mark, then press Enter ",
                     refinement.trialsDone() + 1);
        std::fflush(stderr);
        enter = std::make_unique<QSocketNotifier>(STDIN_FILENO, QSocketNotifier::Read);
        QObject::connect(enter.get(), &QSocketNotifier::activated, &client, [&] {
            char line[256];
            const ssize_t n = ::read(STDIN_FILENO, line, sizeof line);
            enter->setEnabled(false);
            if (n <= 0)
                return run.stop();
            runner.confirmPutBack();
        });
    });
    QObject::connect(&run, &RobotRefinement::trialRecorded, &client, [&](int, double fitness, double dx) {
        printTrial(fitness, dx, false);
        if (interruptionRequested() && !interrupted) {
            interrupted = true;
            run.stop();
        }
    });
    QObject::connect(&run, &RobotRefinement::finished, &client, [&](bool) { link.finish(Success); });
    QObject::connect(&run, &RobotRefinement::failed, &client,
                     [&](const QString &message) { link.fail(message, RuntimeFailure); });
    return link.run([&] {
        if (client.hello().organismHash != gait.organismHash)
            return link.fail(QStringLiteral("the gait is for organism %1, %2 is %3 %4")
                                 .arg(qs(gait.organismHash.substr(0, 12)), client.peerName(),
                                      qs(client.hello().organismName), qs(client.hello().organismHash.substr(0, 12))),
                             BadInput);
        // Each trial's own limits (a pose each second, its seconds plus slack) bound it from here.
        link.disarmDeadline();
        run.start();
    });
}

} // namespace

int runRefine(const QStringList &arguments)
{
    const QString verb = QStringLiteral("refine");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Refine a gait on a robot in a few trials: each trial runs a candidate gait for S seconds and scores how "
        "far it went; the best gait is written with every trial recorded (docs/refinement.md)."));
    parser.addPositionalArgument(QStringLiteral("gait"), QStringLiteral("Start gait (JSON)."), QStringLiteral("GAIT"));
    LinkCommand::addOptions(parser, 10);
    parser.addOptions({
        {QStringLiteral("pose-from"), QStringLiteral("With --to: the tracker, tcp://HOST:PORT or udp://HOST:PORT (default: TCP "
                                                     "on the robot's host, its link port + 1)."),
         QStringLiteral("URL")},
        {QStringLiteral("reset"), QStringLiteral("With --to: put the robot back by a reset request (robots started with "
                                                 "--allow-reset) instead of by hand.")},
        {QStringLiteral("emulate"), QStringLiteral("Run the trials on loco-robotd's robot in process: ode or mujoco."),
         QStringLiteral("ENGINE")},
        {QStringLiteral("robot"), QStringLiteral("With --emulate: the robot file the gait was made for."),
         QStringLiteral("FILE")},
        {QStringLiteral("profile"), QStringLiteral("With --emulate: a robot profile (docs/robot-profile.md)."),
         QStringLiteral("FILE")},
        {QStringLiteral("trials"), QStringLiteral("Trials, the start gait's own included (default 20)."),
         QStringLiteral("N")},
        {QStringLiteral("out"), QStringLiteral("Where to write the refined gait."), QStringLiteral("FILE")},
        {QStringLiteral("method"), QStringLiteral("cmaes, bobyqa or lipo (default cmaes)."), QStringLiteral("M"),
         QStringLiteral("cmaes")},
        {QStringLiteral("parameters"), QStringLiteral("all or shared-frequency (default shared-frequency)."),
         QStringLiteral("SET"), QStringLiteral("shared-frequency")},
        {QStringLiteral("step"), QStringLiteral("First step as a fraction of each range (default 0.1)."),
         QStringLiteral("F")},
        {QStringLiteral("seed"), QStringLiteral("Seed of the method (default 1)."), QStringLiteral("N"),
         QStringLiteral("1")},
        {QStringLiteral("seconds"), QStringLiteral("Length of each trial (default: the gait's duration)."),
         QStringLiteral("S")},
        {QStringLiteral("record"), QStringLiteral("The refinement record (default OUT.record.jsonl)."),
         QStringLiteral("FILE")},
        {QStringLiteral("resume"), QStringLiteral("Go on from this record: its trials are replayed, not rerun."),
         QStringLiteral("RECORD")},
        {QStringLiteral("json"), QStringLiteral("Print the summary as JSON.")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1 || !parser.isSet(QStringLiteral("out"))) {
        printUsageError(verb, QStringLiteral("usage: loco refine GAIT (--to URL | --emulate ENGINE --robot FILE) "
                                             "--out G.json [--trials N] [--method M] [--resume RECORD]"));
        return BadInput;
    }
    if (parser.isSet(QStringLiteral("to")) == parser.isSet(QStringLiteral("emulate"))) {
        printUsageError(verb, QStringLiteral("give exactly one of --to URL and --emulate ENGINE"));
        return BadInput;
    }
    const std::optional<RefineSettings> settings = readSettings(parser, verb);
    if (!settings)
        return BadInput;
    const QString gaitPath = parser.positionalArguments().front();
    Result<Gait> gait = loadGaitFile(gaitPath.toStdString());
    if (!gait) {
        printError(gait.error());
        return BadInput;
    }
    bool bad = false;
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    if (bad)
        return BadInput;
    if (seconds && !(*seconds > 0 && *seconds <= 600)) {
        printUsageError(verb, QStringLiteral("--seconds must be in (0, 600]"));
        return BadInput;
    }
    const double trialSeconds = seconds.value_or(gait->duration);
    const bool onRobot = parser.isSet(QStringLiteral("to"));
    std::optional<Emulator> emulator;
    std::optional<LinkCommand> link;
    QString poseUrl;
    std::string robotName;
    if (onRobot) {
        link.emplace(verb, parser);
        if (!link->readOptions())
            return BadInput;
        const std::optional<QString> url = poseSourceUrl(parser, verb);
        if (!url)
            return BadInput;
        poseUrl = *url;
        if (!parser.isSet(QStringLiteral("reset")) && isatty(STDIN_FILENO) != 1) {
            printUsageError(verb, QStringLiteral("no terminal to confirm that the robot is back on its start mark "
                                                 "before each trial; run it from a terminal, or pass --reset for a "
                                                 "robot started with --allow-reset"));
            return BadInput;
        }
        robotName = parser.value(QStringLiteral("to")).toStdString();
    } else {
        emulator = makeEmulator(parser, *gait, trialSeconds, verb);
        if (!emulator)
            return BadInput;
        robotName = emulator->name;
    }

    const QString out = parser.value(QStringLiteral("out"));
    const QString recordPath = parser.isSet(QStringLiteral("resume")) ? parser.value(QStringLiteral("resume"))
                               : parser.isSet(QStringLiteral("record")) ? parser.value(QStringLiteral("record"))
                                                                         : out + QStringLiteral(".record.jsonl");
    Refinement refinement(*gait, *settings);
    const RefinementHeader header = refinement.header(robotName, trialSeconds);
    std::optional<RefinementRecord> record;
    if (parser.isSet(QStringLiteral("resume"))) {
        Result<RefinementRecord> loaded = RefinementRecord::load(recordPath.toStdString());
        if (!loaded) {
            printError(loaded.error());
            return BadInput;
        }
        RefinementHeader recorded = loaded->header();
        // More trials than the record's budget is how a finished run goes on.
        recorded.trials = header.trials;
        if (!(recorded == header)) {
            printError(Error{recordPath.toStdString(), 1, 1,
                             "this record is of another refinement (method " + loaded->header().method + ", seed "
                                 + std::to_string(loaded->header().seed) + ", robot '" + loaded->header().robot
                                 + "'): resume it with the same gait, robot and options"});
            return BadInput;
        }
        if (Result<void> replayed = refinement.replay(loaded->trials(), recordPath.toStdString()); !replayed) {
            printError(replayed.error());
            return BadInput;
        }
        if (Result<void> rewritten = loaded->rewrite(header); !rewritten) {
            printError(rewritten.error());
            return RuntimeFailure;
        }
        record = std::move(loaded).value();
        if (!parser.isSet(QStringLiteral("json")))
            std::printf("resumed %s: %d trials replayed\n", qPrintable(recordPath), refinement.trialsDone());
    } else {
        Result<RefinementRecord> created = RefinementRecord::create(recordPath.toStdString(), header);
        if (!created) {
            printError(created.error());
            return RuntimeFailure;
        }
        record = std::move(created).value();
    }

    const bool json = parser.isSet(QStringLiteral("json"));
    auto printTrial = [&](double fitness, double dx, bool unstable) {
        if (json)
            return;
        std::printf("trial %d/%d: fitness %.4f (dx %.3f m)%s, best %.4f (trial %d)\n", refinement.trialsDone(),
                    settings->trials, fitness, dx, unstable ? ", unstable" : "", *refinement.bestFitness(),
                    refinement.bestTrial() + 1);
        std::fflush(stdout);
    };
    installInterruptionHandlers();
    bool interrupted = false;
    if (onRobot) {
        const int exit = runOnRobot(*link, poseUrl, parser.isSet(QStringLiteral("reset")), refinement, *record, *gait,
                                    trialSeconds, printTrial, interrupted);
        if (exit != Success) {
            // What was recorded stays; the gait so far is still written.
            if (refinement.trialsDone() > 0)
                (void)saveGaitFile(refinement.refinedGait(robotName, trialSeconds), out.toStdString());
            return exit;
        }
    } else {
        while (const std::optional<std::vector<double>> candidate = refinement.next()) {
            if (interruptionRequested()) {
                interrupted = true;
                break;
            }
            const TrialOutcome outcome = runPlantTrial(*emulator->plant, gait->kind, *candidate, emulator->settings);
            refinement.report(outcome.fitness, outcome.motion);
            if (Result<void> appended = record->append({*candidate, outcome.fitness, outcome.motion,
                                                        utcNow().toStdString()});
                !appended) {
                printError(appended.error());
                return RuntimeFailure;
            }
            printTrial(outcome.fitness, outcome.motion.dx, outcome.unstable);
        }
    }
    if (!saveGaitFile(refinement.refinedGait(robotName, trialSeconds), out.toStdString())) {
        printError(Error{out.toStdString(), 0, 0, "cannot write the refined gait"});
        return RuntimeFailure;
    }
    if (json)
        std::printf("%s\n", QJsonDocument(summaryJson(refinement, out, recordPath, interrupted))
                                .toJson(QJsonDocument::Compact)
                                .constData());
    else
        std::printf("%s %s: best fitness %.4f (trial %d; the start gait scored %.4f); record %s\n",
                    interrupted ? "stopped, wrote" : "wrote", qPrintable(out), refinement.bestFitness().value_or(0),
                    refinement.bestTrial() + 1, refinement.fitnessHistory().empty() ? 0.0 : refinement.fitnessHistory()[0],
                    qPrintable(recordPath));
    return interrupted ? RuntimeFailure : Success;
}

} // namespace loco::cli
