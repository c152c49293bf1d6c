// SPDX-License-Identifier: GPL-3.0-or-later
#include "simulatecommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "fitness/evaluation.h"
#include "gait/gait.h"
#include "gait/simconfigjson.h"
#include "gaitsetup.h"
#include "optim/evaluator.h"
#include "optim/rangespread.h"
#include "physicsoptions.h"
#include "qtstring.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstdio>

namespace loco::cli {

namespace {

// `simulate --physics-ranges`: the gait under each drawn physics, and its
// mean, worst and best.
int printRangeSpread(const Organism &organism, const Gait &gait, const EvaluationSettings &settings,
                     const FailureScenario &failures, const PhysicsRanges &ranges, const std::vector<SimConfig> &physics,
                     int threads, bool json)
{
    Evaluator evaluator(threads);
    const RangeSpread spread = measureRangeSpread(organism, gait.kind, gait.parameters, settings, physics, failures,
                                                  evaluator);
    const QJsonArray drawn = drawnPhysicsToJson(ranges, physics);
    if (json) {
        QJsonArray each;
        for (std::size_t i = 0; i < spread.each.size(); ++i) {
            QJsonObject one = drawn.at(static_cast<qsizetype>(i)).toObject();
            one.insert(QStringLiteral("fitness"), spread.each[i].fitness);
            one.insert(QStringLiteral("dx"), spread.each[i].motion.dx);
            one.insert(QStringLiteral("unstable"), spread.each[i].sim.unstable);
            each.append(one);
        }
        const auto triple = [](double mean, double worst, double best) {
            return QJsonObject{{QStringLiteral("mean"), mean}, {QStringLiteral("worst"), worst}, {QStringLiteral("best"), best}};
        };
        const QJsonObject out{
            {QStringLiteral("robot"), qs(organism.name())},
            {QStringLiteral("organism_hash"), qs(organism.contentHash())},
            {QStringLiteral("failures"), qs(failures.toString())},
            {QStringLiteral("seconds"), settings.duration},
            {QStringLiteral("sim_ranges"), ranges.toJson()},
            {QStringLiteral("physics"), each},
            {QStringLiteral("dx"), triple(spread.meanDx, spread.worstDx, spread.bestDx)},
            {QStringLiteral("fitness"), triple(spread.meanFitness, spread.worstFitness, spread.bestFitness)},
            {QStringLiteral("unstable"), spread.unstable},
            {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
            {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        };
        std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        return Success;
    }
    std::printf("robot      %s (%s)\n", organism.name().c_str(), organism.contentHash().substr(0, 12).c_str());
    std::printf("physics    %d drawn (%s)\n", ranges.samples, std::string(distributionName(ranges.distribution)).c_str());
    for (std::size_t i = 0; i < spread.each.size(); ++i) {
        const QJsonObject one = drawn.at(static_cast<qsizetype>(i)).toObject();
        std::string fields;
        for (auto it = one.begin(); it != one.end(); ++it)
            fields += " " + it.key().toStdString() + "=" + QString::number(it.value().toDouble(), 'g', 4).toStdString();
        std::printf("  %2zu%s: dx %.4f m, fitness %.4f%s\n", i + 1, fields.c_str(), spread.each[i].motion.dx,
                    spread.each[i].fitness, spread.each[i].sim.unstable ? " (unstable)" : "");
    }
    std::printf("dx         mean %.6f  worst %.6f  best %.6f m\n", spread.meanDx, spread.worstDx, spread.bestDx);
    std::printf("fitness    mean %.6f  worst %.6f  best %.6f\n", spread.meanFitness, spread.worstFitness,
                spread.bestFitness);
    std::printf("unstable   %d of %zu\n", spread.unstable, spread.each.size());
    return Success;
}

} // namespace

int runSimulate(const QStringList &arguments)
{
    const QString verb = QStringLiteral("simulate");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Simulate a robot driven by a gait and print its fitness."));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file (JSON)."), QStringLiteral("G")},
        {QStringLiteral("seconds"), QStringLiteral("Seconds of gait (default: the gait's, 10)."), QStringLiteral("S")},
        {QStringLiteral("task"), QStringLiteral("forward, backward, rotate-left or rotate-right (default: the gait's)."),
         QStringLiteral("T")},
        {QStringLiteral("fail"), QStringLiteral("Failures MODULE:STATE[=VALUE],... e.g. 2:stuck=0,4:limp,5:weak=0.3 "
                                                "(default: the gait's; 'none' for a healthy robot)."),
         QStringLiteral("SCENARIO")},
        {QStringLiteral("trajectory"), QStringLiteral("Write the trajectory as CSV."), QStringLiteral("FILE")},
        {QStringLiteral("json"), QStringLiteral("Print a JSON object.")},
        {QStringLiteral("seed"), QStringLiteral("With --physics-ranges: the seed the k physics are drawn from (default 1;\n"
                                                "a run's own physics: its seed)."),
         QStringLiteral("S"), QStringLiteral("1")},
        {QStringLiteral("threads"), QStringLiteral("With --physics-ranges: simulation threads (default 0: all cores)."),
         QStringLiteral("T"), QStringLiteral("0")},
    });
    parser.addOptions(physicsOptions()); // default: the physics and weights the gait records
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1 || !parser.isSet(QStringLiteral("gait"))) {
        printUsageError(verb, QStringLiteral("usage: loco simulate ROBOT --gait G"));
        return BadInput;
    }
    bool bad = false;
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    if (bad)
        return BadInput;

    auto loaded = loadRobotAndGait(parser.positionalArguments().front(), parser.value(QStringLiteral("gait")));
    if (!loaded)
        return BadInput;
    const Organism *organism = &loaded->organism;
    const Gait *gait = &loaded->gait;
    Error error;

    EvaluationSettings settings{gait->task, gait->weights, gait->duration};
    SimConfig config = gait->config;
    if (seconds) {
        if (!(*seconds > 0 && *seconds <= 3600)) {
            printUsageError(verb, QStringLiteral("--seconds must be in (0, 3600]"));
            return BadInput;
        }
        settings.duration = *seconds;
    }
    if (parser.isSet(QStringLiteral("task"))) {
        const auto task = taskFromName(parser.value(QStringLiteral("task")).toStdString());
        if (!task) {
            printUsageError(verb, QStringLiteral("unknown task '%1'; expected forward, backward, rotate-left or rotate-right")
                                      .arg(parser.value(QStringLiteral("task"))));
            return BadInput;
        }
        settings.task = *task;
    }
    const auto chosen = failOption(parser, organism->moduleCount(), gait->failures);
    if (!chosen)
        return BadInput;
    const FailureScenario failures = *chosen;
    if (!applyPhysicsOptions(parser, verb, config, settings.weights))
        return BadInput;
    std::optional<PhysicsRanges> ranges;
    if (!applyPhysicsRangesOption(parser, ranges))
        return BadInput;
    if (ranges) {
        bool seedOk = false, threadsOk = false;
        const std::uint64_t seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
        const int threads = parser.value(QStringLiteral("threads")).toInt(&threadsOk);
        if (!seedOk || !threadsOk || threads < 0 || threads > 256) {
            printUsageError(verb, QStringLiteral("--seed must be a non-negative integer, --threads 0..256"));
            return BadInput;
        }
        return printRangeSpread(*organism, *gait, settings, failures, *ranges, ranges->draw(config, seed), threads,
                                parser.isSet(QStringLiteral("json")));
    }

    const Simulator simulator(*organism, config, failures);
    SimOptions options;
    options.record = parser.isSet(QStringLiteral("trajectory"));
    const auto start = std::chrono::steady_clock::now();
    const Evaluation result = evaluate(simulator, gait->kind, gait->parameters, settings, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double simulated = double(result.sim.steps) * config.dt;
    const double realtime = wall > 0 ? simulated / wall : 0;

    if (options.record && !writeTextFile(parser.value(QStringLiteral("trajectory")), result.sim.trajectory.toCsv())) {
        std::fprintf(stderr, "%s: cannot write the trajectory\n", qPrintable(parser.value(QStringLiteral("trajectory"))));
        return RuntimeFailure;
    }
    if (parser.isSet(QStringLiteral("json"))) {
        const QJsonObject out{
            {QStringLiteral("robot"), qs(organism->name())},
            {QStringLiteral("organism_hash"), qs(organism->contentHash())},
            {QStringLiteral("cpg"), qs(cpgKindName(gait->kind))},
            {QStringLiteral("task"), qs(taskName(settings.task))},
            {QStringLiteral("failures"), qs(failures.toString())},
            {QStringLiteral("seconds"), settings.duration},
            {QStringLiteral("fitness"), result.fitness},
            {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
            {QStringLiteral("weights"),
             QJsonObject{{QStringLiteral("a"), settings.weights.a}, {QStringLiteral("b"), settings.weights.b}}},
            {QStringLiteral("dx"), result.motion.dx},
            {QStringLiteral("dy"), result.motion.dy},
            {QStringLiteral("dheading"), result.motion.dheading},
            {QStringLiteral("unstable"), result.sim.unstable},
            {QStringLiteral("unstable_reason"), qs(result.sim.unstableReason)},
            {QStringLiteral("steps"), static_cast<double>(result.sim.steps)},
            {QStringLiteral("wall_seconds"), wall},
            {QStringLiteral("realtime_factor"), realtime},
            {QStringLiteral("sim_config"), simConfigToJson(config)},
            {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        };
        std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        return Success;
    }
    std::printf("robot      %s (%s)\n", organism->name().c_str(), organism->contentHash().substr(0, 12).c_str());
    std::printf("gait       %s CPG, task %s, %.3g s%s%s\n", std::string(cpgKindName(gait->kind)).c_str(),
                std::string(taskName(settings.task)).c_str(), settings.duration,
                failures.isHealthy() ? "" : ", failures ", failures.toString().c_str());
    std::printf("fitness    %.6f (Eq. 4.1, a=%g b=%g, distance in module lengths of %g m)\n", result.fitness,
                settings.weights.a, settings.weights.b, config.moduleSize);
    std::printf("mean dx    %.6f m\n", result.motion.dx);
    std::printf("dheading   %.6f rad\n", result.motion.dheading);
    std::printf("unstable   %s%s%s\n", result.sim.unstable ? "yes" : "no", result.sim.unstable ? ": " : "",
                result.sim.unstableReason.c_str());
    std::printf("wall time  %.3f s for %.3g simulated s (%.0fx real time, dt %.4g s)\n", wall, simulated, realtime,
                config.dt);
    return Success;
}

} // namespace loco::cli
