// SPDX-License-Identifier: GPL-3.0-or-later
// loco: the LocoStudio command line. Each verb parses its own options.
#include "exitcode.h"
#include "benchcommand.h"
#include "exportcommand.h"
#include "experimentcommand.h"
#include "failurescommand.h"
#include "gaitcommand.h"
#include "librarycommand.h"
#include "optimizecommand.h"
#include "pushcommand.h"
#include "refinecommand.h"
#include "trialcommand.h"
#include "paircommand.h"
#include "robotinfocommand.h"
#include "setfailedcommand.h"
#include "shapescommand.h"
#include "stopcommand.h"
#include "telemetrycommand.h"
#include "calibratecommand.h"
#include "rendercommand.h"
#include "reportcommand.h"
#include "infocommand.h"
#include "simulatecommand.h"
#include "validatecommand.h"

#include <QApplication>
#include <QCoreApplication>
#include <QStringList>

#include <cstdio>
#include <functional>
#include <map>
#include <memory>

namespace {

const char *const kUsage =
    "Usage: loco VERB [OPTIONS] ...\n"
    "LocoStudio command line: modular-robot locomotion.\n\n"
    "Verbs:\n"
    "  validate FILE...        check robot files, report every problem\n"
    "  info FILE [--json]      module table and CPG parameter counts\n"
    "  gait wave ROBOT         write the thesis's travelling-wave gait\n"
    "  simulate ROBOT --gait G  simulate a gait, print fitness and speed\n"
    "  render ROBOT --gait G (--out DIR | --clip FILE)   PNG frames, GIF or MP4\n"
    "  bench sim [--json]      simulation and rendering speed\n"
    "  optimize ROBOT --cpg K --method M   tune a CPG (pso, ga, fe-*, cmaes, hybrid; also under mpirun)\n"
    "  failures ROBOT --gait G --max-failed K   a gait under every failure\n"
    "  library ROBOT --failures single|pairs --out LIB.json   a gait for every failure (also under mpirun)\n"
    "  shapes --modules N --out DIR [--minutes M]   search robot shapes and their gaits (also under mpirun)\n"
    "  experiment SPEC --out DIR [--resume]   run a study (also under mpirun)\n"
    "  report DIR              report.html, tables and figures of a study\n"
    "  export urdf|mjcf ROBOT | export c GAIT   URDF or MuJoCo model of the robot, C99 firmware of a gait\n"
    "  push GAIT --to URL [--start]   upload a gait to a robot (and run it)\n"
    "  refine GAIT --to URL --out G   refine a gait in a few trials on a robot (or --emulate E --robot R)\n"
    "  stop --to URL [--emergency]    stop a robot (at once with --emergency)\n"
    "  set-failed FAILURES --to URL   tell a robot its failed modules (2:stuck=0,4:limp | none)\n"
    "  telemetry --to URL [--csv F]   record a robot's commanded and actual angles\n"
    "  robot-info --to URL [--json]   who a robot is: modules, organism, gait\n"
    "  pair URL [--code CODE]         pair with a robot: store its key to sign commands\n"
    "  calibrate --to URL --out CAL.json   fit the simulator's physics to a robot\n"
    "  trial GAIT --to URL [--reset]  run a gait on a robot, measure it by its tracker, beside the simulator\n\n"
    "Options:\n"
    "  -h, --help              show this help (or 'loco VERB --help')\n"
    "  -v, --version           show the version\n\n"
    "Exit status: 0 success, 1 runtime failure, 2 bad input or usage.\n";

} // namespace

int main(int argc, char **argv)
{
    // QCustomPlot draws on QPixmap: the verbs that write figures need a
    // QApplication, on the offscreen platform unless one is chosen.
    const bool draws = argc > 1 && (qstrcmp(argv[1], "report") == 0 || qstrcmp(argv[1], "experiment") == 0);
    if (draws && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    const std::unique_ptr<QCoreApplication> app =
        draws ? std::make_unique<QApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("loco"));
    QCoreApplication::setApplicationVersion(QStringLiteral(LOCO_VERSION));

    QStringList args = QCoreApplication::arguments();
    if (args.size() < 2) {
        std::fputs(kUsage, stderr);
        return loco::cli::BadInput;
    }
    const QString verb = args.at(1);
    if (verb == QLatin1String("-h") || verb == QLatin1String("--help") || verb == QLatin1String("help")) {
        std::fputs(kUsage, stdout);
        return loco::cli::Success;
    }
    if (verb == QLatin1String("-v") || verb == QLatin1String("--version")) {
        std::printf("loco %s\n", LOCO_VERSION);
        return loco::cli::Success;
    }
    const std::map<QString, std::function<int(const QStringList &)>> verbs{
        {QStringLiteral("validate"), loco::cli::runValidate},
        {QStringLiteral("info"), loco::cli::runInfo},
        {QStringLiteral("gait"), loco::cli::runGait},
        {QStringLiteral("simulate"), loco::cli::runSimulate},
        {QStringLiteral("render"), loco::cli::runRender},
        {QStringLiteral("bench"), loco::cli::runBench},
        {QStringLiteral("optimize"), loco::cli::runOptimize},
        {QStringLiteral("failures"), loco::cli::runFailures},
        {QStringLiteral("library"), loco::cli::runLibrary},
        {QStringLiteral("push"), loco::cli::runPush},
        {QStringLiteral("trial"), loco::cli::runTrial},
        {QStringLiteral("refine"), loco::cli::runRefine},
        {QStringLiteral("stop"), loco::cli::runStop},
        {QStringLiteral("set-failed"), loco::cli::runSetFailed},
        {QStringLiteral("telemetry"), loco::cli::runTelemetry},
        {QStringLiteral("robot-info"), loco::cli::runRobotInfo},
        {QStringLiteral("pair"), loco::cli::runPair},
        {QStringLiteral("calibrate"), loco::cli::runCalibrate},
        {QStringLiteral("report"), loco::cli::runReport},
        {QStringLiteral("experiment"), loco::cli::runExperiment},
        {QStringLiteral("shapes"), loco::cli::runShapes},
        {QStringLiteral("export"), loco::cli::runExport},
    };
    const auto it = verbs.find(verb);
    if (it == verbs.end()) {
        std::fprintf(stderr, "loco: unknown verb '%s'\n\n%s", qPrintable(verb), kUsage);
        return loco::cli::BadInput;
    }
    args.removeAt(1); // the verb's parser sees "loco OPTIONS..."
    args[0] = QStringLiteral("loco ") + verb;
    return it->second(args);
}
