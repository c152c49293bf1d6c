// SPDX-License-Identifier: GPL-3.0-or-later
#include "benchcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "physicsoptions.h"
#include "fitness/evaluation.h"
#include "render/camera.h"
#include "render/offscreenrenderer.h"
#include "sim/barereplay.h"
#include "cpg/travellingwave.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstdio>
#include <thread>

namespace loco::cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct RobotFigures
{
    std::string name;
    std::string path;       // "reference" or "fast"
    SimConfig config;
    long long steps = 0;
    double stepsPerSecond = 0;
    double realtimeFactor = 0;
    double overheadVsBare = 0;
    double speedup2Threads = 0;
    bool sameMotion = false;
    double fitness = 0;     // of the wave gait: the paths' accuracy at a glance
    StepProfile profile;    // one profiled bare replay
};

// Best of `repeats`: the least disturbed run is the closest to the code's cost.
template <typename F>
double bestTime(int repeats, F &&work)
{
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto start = Clock::now();
        work();
        best = std::min(best, secondsSince(start));
    }
    return best;
}

RobotFigures measureRobot(const Organism &organism, const SimConfig &config, double seconds, int repeats)
{
    const Simulator simulator(organism, config);
    const std::vector<double> wave = forwardWave(organism.moduleCount());
    const EvaluationSettings settings{Task::Forward, {}, seconds};
    auto once = [&] { return evaluate(simulator, CpgKind::Sine, wave, settings); };

    RobotFigures figures;
    figures.name = organism.name();
    figures.config = config;
    std::vector<double> motorLog;
    SimOptions logging;
    logging.motorLog = &motorLog;
    const Evaluation logged = evaluate(simulator, CpgKind::Sine, wave, settings, logging);
    figures.steps = logged.sim.steps;
    figures.fitness = logged.fitness;
    replayBare(simulator.model(), config, motorLog, &figures.profile);

    const double ours = bestTime(repeats, once);
    BareReplayResult bare;
    const double bareTime = bestTime(repeats, [&] { bare = replayBare(simulator.model(), config, motorLog); });
    figures.sameMotion = bare.bodyPositions == logged.sim.endBodyPositions;
    figures.stepsPerSecond = double(figures.steps) / ours;
    figures.realtimeFactor = double(figures.steps) * config.dt / ours;
    figures.overheadVsBare = ours / bareTime;

    // Throughput of two simulations at once on two threads against one thread
    // doing the same work in turn.
    constexpr int kRunsPerThread = 3;
    const double serial = bestTime(repeats, [&] {
        for (int r = 0; r < 2 * kRunsPerThread; ++r)
            once();
    });
    const double parallel = bestTime(repeats, [&] {
        std::thread other([&] {
            for (int r = 0; r < kRunsPerThread; ++r)
                once();
        });
        for (int r = 0; r < kRunsPerThread; ++r)
            once();
        other.join();
    });
    figures.speedup2Threads = serial / parallel;
    return figures;
}

double measureRenderFps(const Organism &organism, int frames)
{
    OffscreenRenderer renderer(640, 480);
    if (!renderer.isValid())
        return 0;
    const Simulator simulator(organism, SimConfig());
    WorldSnapshot last;
    SimOptions options;
    options.observer = [&](const WorldSnapshot &s) {
        last = s;
        return true;
    };
    options.observeEvery = 50;
    evaluate(simulator, CpgKind::Sine, forwardWave(organism.moduleCount()),
             {Task::Forward, {}, 2.0}, options);
    const Camera camera = Camera::framing(last, 640.0 / 480.0);
    renderer.render(last, camera); // first frame pays for shader compilation
    const auto start = Clock::now();
    for (int i = 0; i < frames; ++i)
        renderer.render(last, camera);
    return frames / secondsSince(start);
}

std::string solverLabel(const SimConfig &config)
{
    if (config.solver == StepSolver::QuickStep)
        return "quickstep(" + std::to_string(config.quickStepIterations) + ")";
    return std::string(solverName(config.solver));
}

QJsonObject profileJson(const RobotFigures &f)
{
    const double steps = double(std::max(1LL, f.steps));
    const double total = f.profile.collideSeconds + f.profile.solveSeconds;
    return QJsonObject{
        {QStringLiteral("collide_share"), total > 0 ? f.profile.collideSeconds / total : 0.0},
        {QStringLiteral("solve_share"), total > 0 ? f.profile.solveSeconds / total : 0.0},
        {QStringLiteral("contacts_per_step"), double(f.profile.contacts) / steps},
        {QStringLiteral("rows_per_step"), double(3 * f.profile.contacts + f.profile.hingeRows) / steps},
    };
}

QJsonObject robotJson(const RobotFigures &f, const RobotFigures *reference)
{
    QJsonObject robot{
        {QStringLiteral("name"), QString::fromStdString(f.name)},
        {QStringLiteral("path"), QString::fromStdString(f.path)},
        {QStringLiteral("solver"), QString::fromStdString(solverLabel(f.config))},
        {QStringLiteral("contacts_per_pair"), f.config.contactsPerPair},
        {QStringLiteral("steps"), static_cast<double>(f.steps)},
        {QStringLiteral("steps_per_second"), f.stepsPerSecond},
        {QStringLiteral("realtime_factor"), f.realtimeFactor},
        {QStringLiteral("overhead_vs_bare_ode"), f.overheadVsBare},
        {QStringLiteral("bare_replay_identical"), f.sameMotion},
        {QStringLiteral("speedup_2_threads"), f.speedup2Threads},
        {QStringLiteral("wave_fitness"), f.fitness},
        {QStringLiteral("profile"), profileJson(f)},
    };
    if (reference)
        robot.insert(QStringLiteral("speed_vs_reference"), f.stepsPerSecond / reference->stepsPerSecond);
    return robot;
}

void printTable(const std::vector<RobotFigures> &all, bool profile)
{
    std::printf("%-10s %-9s %-14s %8s %10s %9s %8s %9s %7s %8s %8s\n", "robot", "path", "solver", "steps",
                "steps/s", "realtime", "vs bare", "2 threads", "replay", "vs ref", "wave fit");
    for (std::size_t i = 0; i < all.size(); ++i) {
        const RobotFigures &f = all[i];
        const bool isFast = i % 2 == 1;
        std::printf("%-10s %-9s %-14s %8lld %10.0f %8.0fx %8.3f %8.2fx %7s %7s %8.3f\n", f.name.c_str(), f.path.c_str(),
                    solverLabel(f.config).c_str(), f.steps, f.stepsPerSecond, f.realtimeFactor, f.overheadVsBare,
                    f.speedup2Threads, f.sameMotion ? "same" : "DIFFERS",
                    isFast ? qPrintable(QString::asprintf("%.2fx", f.stepsPerSecond / all[i - 1].stepsPerSecond))
                           : "",
                    f.fitness);
    }
    if (!profile)
        return;
    std::printf("\nwhere a step's time goes (one bare replay of the same motion):\n");
    std::printf("%-10s %-9s %9s %9s %13s %13s\n", "robot", "path", "collide", "solve", "contacts/step", "rows/step");
    for (const RobotFigures &f : all) {
        const QJsonObject p = profileJson(f);
        std::printf("%-10s %-9s %8.1f%% %8.1f%% %13.1f %13.1f\n", f.name.c_str(), f.path.c_str(),
                    100 * p[QStringLiteral("collide_share")].toDouble(), 100 * p[QStringLiteral("solve_share")].toDouble(),
                    p[QStringLiteral("contacts_per_step")].toDouble(), p[QStringLiteral("rows_per_step")].toDouble());
    }
}

} // namespace

int runBench(const QStringList &arguments)
{
    const QString verb = QStringLiteral("bench");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Measure, in one run, every robot on the reference path (dWorldStep, four contacts per touching pair)\n"
        "and on the opt-in fast path (QuickStep, 20 iterations, or --sim-config FILE on top of the default): steps per second and real-time\n"
        "factor on one thread, the speed against the reference, the overhead over a bare ODE loop replaying\n"
        "the same motion, two-thread throughput, and OSMesa frames per second at 640x480. Figures are\n"
        "ratios of this run, not absolute promises."));
    parser.addPositionalArgument(QStringLiteral("what"), QStringLiteral("What to measure: sim."), QStringLiteral("sim"));
    parser.addOptions({
        {QStringLiteral("json"), QStringLiteral("Print a JSON object.")},
        {QStringLiteral("quick"), QStringLiteral("Short runs (for the test suite): 1 s of gait, 1 repeat.")},
        {QStringLiteral("profile"), QStringLiteral("Also print where a step's time goes: collision against the solver, contacts and rows.")},
        {QStringLiteral("robots"), QStringLiteral("Directory of robots (default robots)."), QStringLiteral("DIR"),
         QStringLiteral("robots")},
        {QStringLiteral("sim-config"), QStringLiteral("The path to compare with the reference: a JSON SimConfig on top of the default (default: QuickStep, 20 iterations)."),
         QStringLiteral("FILE")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments() != QStringList{QStringLiteral("sim")}) {
        printUsageError(verb, QStringLiteral("usage: loco bench sim [--json] [--quick] [--profile] [--sim-config FILE]"));
        return BadInput;
    }
    const bool given = parser.isSet(QStringLiteral("sim-config"));
    SimConfig fast = given ? SimConfig() : fastSimConfig();
    if (given && !loadSimConfigOption(parser.value(QStringLiteral("sim-config")), fast))
        return BadInput;
    const SimConfig reference = referenceSimConfig();
    const bool quick = parser.isSet(QStringLiteral("quick"));
    const double seconds = quick ? 1.0 : 10.0;
    const int repeats = quick ? 1 : 5;

    const QDir dir(parser.value(QStringLiteral("robots")));
    const QStringList files = dir.entryList({QStringLiteral("*.grid")}, QDir::Files, QDir::Name);
    if (files.isEmpty()) {
        std::fprintf(stderr, "%s: no robot files (*.grid) here\n", qPrintable(dir.path()));
        return BadInput;
    }
    std::vector<RobotFigures> all; // per robot: reference, then fast
    std::optional<Organism> snake5;
    for (const QString &file : files) {
        const auto organism = loadOrganism(dir.filePath(file));
        if (!organism)
            return BadInput;
        if (organism->name() == "snake5")
            snake5 = organism;
        for (const auto &[path, config] : {std::pair{"reference", reference}, std::pair{"fast", fast}}) {
            all.push_back(measureRobot(*organism, config, seconds, repeats));
            all.back().path = path;
        }
        if (!parser.isSet(QStringLiteral("json")))
            std::fprintf(stderr, "measured %s\n", organism->name().c_str());
    }
    const double fps = measureRenderFps(snake5 ? *snake5 : *loadOrganism(dir.filePath(files.front())), quick ? 10 : 200);

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray robots;
        for (std::size_t i = 0; i < all.size(); ++i)
            robots.append(robotJson(all[i], i % 2 == 1 ? &all[i - 1] : nullptr));
        const QJsonObject out{
            {QStringLiteral("robots"), robots},
            {QStringLiteral("render_fps_640x480"), fps},
            {QStringLiteral("gait"), QStringLiteral("sine travelling wave c=-3, A=pi/5, f=0.2 Hz")},
            {QStringLiteral("seconds_of_gait"), seconds},
            {QStringLiteral("repeats"), repeats},
            {QStringLiteral("dt"), fast.dt},
            {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        };
        std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        return Success;
    }
    printTable(all, parser.isSet(QStringLiteral("profile")));
    std::printf("OSMesa render at 640x480: %.0f frames/s\n", fps);
    std::printf("(dt %.4g s, %g s of the travelling-wave gait, best of %d)\n", fast.dt, seconds, repeats);
    return Success;
}

} // namespace loco::cli
