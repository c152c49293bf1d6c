// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizecommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "gait/gait.h"
#include "interruption.h"
#include "optim/bestgait.h"
#include "optim/jsonvector.h"
#include "optim/optimizationrequest.h"
#include "optim/optimizationrun.h"
#include "physicsoptions.h"
#include "progressbar.h"

#include <QFile>
#include <QJsonDocument>

#ifdef LOCO_HAVE_MPI
#include "mpibatchspreader.h"
#include "mpisession.h"
#endif

#include <cmath>
#include <cstdio>
#include <memory>

namespace loco::cli {

namespace {

// The request, the robot it is for and the problem they make (made once:
// a scenarios:FILE that is a pipe can be read only once).
struct OptimizeInput
{
    OptimizationRequest request;
    Organism organism;
    LocomotionProblem problem;
};

// Prints a request problem as the option that set it and what it must be.
void printRequestError(const QString &verb, const RequestError &error)
{
    if (error.key == "failures" || error.key == "scenarios")
        printUsageError(verb, QStringLiteral("--failures: ") + error.message);
    else
        printUsageError(verb, optionForKey(error.key) + QLatin1Char(' ') + error.message);
}

// Reads every option into a request, which checks them; prints the problem
// and returns nullopt on bad input.
std::optional<OptimizeInput> readRequest(const QCommandLineParser &parser, const QString &verb)
{
    OptimizationRequest r;
    auto usage = [&](const QString &message) {
        printUsageError(verb, message);
        return std::nullopt;
    };
    if (parser.positionalArguments().size() != 1)
        return usage(QStringLiteral("usage: loco optimize ROBOT --cpg KIND --method METHOD"));
    const auto kind = cpgKindFromName(parser.value(QStringLiteral("cpg")).toStdString());
    if (!kind)
        return usage(QStringLiteral("--cpg must be %1").arg(QString::fromStdString(cpgKindChoices())));
    r.kind = *kind;
    r.method = parser.value(QStringLiteral("method")).toStdString();
    const auto task = taskFromName(parser.value(QStringLiteral("task")).toStdString());
    if (!task)
        return usage(QStringLiteral("--task must be forward, backward, rotate-left or rotate-right"));
    r.task = *task;
    const auto aggregate = aggregateFromName(parser.value(QStringLiteral("aggregate")).toStdString());
    if (!aggregate)
        return usage(QStringLiteral("--aggregate must be sum, mean or min"));
    r.aggregate = *aggregate;
    r.failures = parser.value(QStringLiteral("failures")).toStdString();
    const QString starts = parser.value(QStringLiteral("starts"));
    if (parser.isSet(QStringLiteral("starts")) && starts != QLatin1String("random") && starts != QLatin1String("structured"))
        return usage(QStringLiteral("--starts must be random or structured"));
    const QString sharing = parser.value(QStringLiteral("sharing"));
    if (sharing != QLatin1String("none") && sharing != QLatin1String("mirror"))
        return usage(QStringLiteral("--sharing must be none or mirror"));
    r.mirrorSharing = sharing == QLatin1String("mirror");
    r.structuredStarts = parser.isSet(QStringLiteral("starts")) ? starts == QLatin1String("structured")
                                                                : r.method == "cmaes" && kDefaultStructuredStarts;
    if (r.failures.starts_with("scenarios:"))
        r.scenarioSource = r.failures.substr(10);

    bool bad = false;
    r.seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad).value_or(10.0);
    const auto iterations = numberOption(parser, QStringLiteral("iterations"), verb, bad);
    const auto evaluations = numberOption(parser, QStringLiteral("evaluations"), verb, bad);
    const auto minutes = numberOption(parser, QStringLiteral("minutes"), verb, bad);
    const auto threads = numberOption(parser, QStringLiteral("threads"), verb, bad);
    r.rMin = numberOption(parser, QStringLiteral("r-min"), verb, bad);
    r.vmax = numberOption(parser, QStringLiteral("vmax"), verb, bad);
    const auto population = numberOption(parser, QStringLiteral("population"), verb, bad);
    if (population && (*population != std::floor(*population) || *population < 0 || *population > 1e6))
        return usage(QStringLiteral("--population must be a whole number"));
    if (population)
        r.coefficients.population = static_cast<int>(*population);
    r.coefficients.c1 = numberOption(parser, QStringLiteral("c1"), verb, bad);
    r.coefficients.c2 = numberOption(parser, QStringLiteral("c2"), verb, bad);
    r.coefficients.inertia = numberOption(parser, QStringLiteral("inertia"), verb, bad);
    r.coefficients.mutationRate = numberOption(parser, QStringLiteral("mutation-rate"), verb, bad);
    r.coefficients.keepFraction = numberOption(parser, QStringLiteral("keep-fraction"), verb, bad);
    r.coefficients.sigma0 = numberOption(parser, QStringLiteral("sigma0"), verb, bad);
    if (bad)
        return std::nullopt;
    if (iterations && evaluations)
        return usage(QStringLiteral("give --iterations or --evaluations, not both"));
    for (const auto &[value, name] : {std::pair{iterations, "--iterations"}, std::pair{evaluations, "--evaluations"},
                                      std::pair{threads, "--threads"}}) {
        if (value && (*value != std::floor(*value) || *value < 0 || *value > 1e9))
            return usage(QStringLiteral("%1 must be a whole number").arg(QLatin1String(name)));
        if (value && *value == 0 && name != std::string_view("--threads"))
            return usage(QStringLiteral("%1 must be positive").arg(QLatin1String(name)));
    }
    if (minutes && !(*minutes > 0))
        return usage(QStringLiteral("--minutes must be positive"));
    // Without any budget: the thesis's 30 iterations. --minutes alone is a wall-clock budget.
    r.iterations = iterations ? static_cast<int>(*iterations) : (evaluations || minutes ? 0 : 30);
    r.evaluations = evaluations ? static_cast<long long>(*evaluations) : 0;
    r.minutes = minutes.value_or(0);
    r.threads = threads ? static_cast<int>(*threads) : 0;
    bool seedOk = false;
    r.seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk)
        return usage(QStringLiteral("--seed must be a non-negative integer"));
    if (!applyPhysicsOptions(parser, verb, r.sim, r.weights) || !applyPhysicsRangesOption(parser, r.simRanges))
        return std::nullopt;
    if (auto valid = r.validate(); !valid) {
        printRequestError(verb, valid.error());
        return std::nullopt;
    }

    auto organism = loadOrganism(parser.positionalArguments().front());
    if (!organism)
        return std::nullopt;
    auto problem = r.problem(*organism); // what depends on the robot: failure modules, mirrored pairs
    if (!problem) {
        printRequestError(verb, problem.error());
        return std::nullopt;
    }
    return OptimizeInput{std::move(r), std::move(*organism), std::move(*problem)};
}

std::string historyCsv(const OptimizationRun &run)
{
    std::string csv = ProgressRecord::csvHeader() + "\n";
    for (const ProgressRecord &r : run.history())
        csv += r.csvRow() + "\n";
    return csv;
}

// Every option of `loco optimize` but the physics ones.
QList<QCommandLineOption> optimizeOptions()
{
    return {
        {QStringLiteral("cpg"), QString::fromStdString(cpgKindChoices()) + QLatin1Char('.'), QStringLiteral("KIND"), QStringLiteral("sine")},
        {QStringLiteral("method"), QStringLiteral("pso, fe-pso, ga, fe-ga, cmaes or hybrid (default %1, docs/gaits.md).")
                                       .arg(QLatin1String(kDefaultMethod.data(), kDefaultMethod.size())),
         QStringLiteral("METHOD"), QString::fromLatin1(kDefaultMethod.data(), kDefaultMethod.size())},
        {QStringLiteral("task"), QStringLiteral("forward, backward, rotate-left or rotate-right."), QStringLiteral("TASK"),
         QStringLiteral("forward")},
        {QStringLiteral("iterations"), QStringLiteral("Iterations to run (default 30)."), QStringLiteral("N")},
        {QStringLiteral("evaluations"), QStringLiteral("Run until this many true evaluations."), QStringLiteral("N")},
        {QStringLiteral("minutes"), QStringLiteral("Run for about this many minutes of wall-clock time (the iteration\n"
                                                   "that crosses it completes; re-run with --iterations N for the same result)."),
         QStringLiteral("M")},
        {QStringLiteral("seconds"), QStringLiteral("Simulated seconds per evaluation (default 10)."), QStringLiteral("S")},
        {QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."), QStringLiteral("S"), QStringLiteral("1")},
        {QStringLiteral("threads"), QStringLiteral("Evaluation threads (default 0: all cores)."), QStringLiteral("T")},
        {QStringLiteral("failures"), QStringLiteral("Training: none, all:K, random:K:N, worst:K:N or scenarios:FILE."),
         QStringLiteral("MODE"), QStringLiteral("none")},
        {QStringLiteral("aggregate"), QStringLiteral("Fitness over scenarios: sum (thesis), mean or min."),
         QStringLiteral("HOW"), QStringLiteral("sum")},
        {QStringLiteral("r-min"), QStringLiteral("Reliability threshold of fe-pso/fe-ga (default thesis Table 4.1)."),
         QStringLiteral("R")},
        {QStringLiteral("vmax"), QStringLiteral("Maximal particle speed of pso/fe-pso (default 0.2)."), QStringLiteral("V")},
        {QStringLiteral("population"), QStringLiteral("Particles of pso/fe-pso (default 20), population of ga/fe-ga\n"
                                                      "(150), offspring lambda of cmaes (4 + floor(3 ln n))."),
         QStringLiteral("N")},
        {QStringLiteral("c1"), QStringLiteral("pso/fe-pso: acceleration toward the particle's own best (default 2)."),
         QStringLiteral("C")},
        {QStringLiteral("c2"), QStringLiteral("pso/fe-pso: acceleration toward the neighbourhood's best (default 2)."),
         QStringLiteral("C")},
        {QStringLiteral("inertia"), QStringLiteral("pso/fe-pso: inertia weight w (default 1)."), QStringLiteral("W")},
        {QStringLiteral("mutation-rate"), QStringLiteral("ga/fe-ga: mutation probability per gene (default 0.05)."),
         QStringLiteral("P")},
        {QStringLiteral("keep-fraction"), QStringLiteral("ga/fe-ga: share of the population kept each generation\n"
                                                         "(default 0.4)."),
         QStringLiteral("F")},
        {QStringLiteral("sigma0"), QStringLiteral("cmaes: initial step size as a fraction of each range (default 0.3;\n"
                                                  "0.2 from structured starts)."),
         QStringLiteral("S")},
        {QStringLiteral("starts"), QStringLiteral("cmaes: random (the box centre) or structured (the best of the\n"
                                                  "travelling waves along the robot; the default, docs/gaits.md)."),
         QStringLiteral("HOW")},
        {QStringLiteral("sharing"), QStringLiteral("sine: none, or mirror (modules mirrored across the long axis share\n"
                                                   "frequency and amplitude; the gait holds every module's parameters)."),
         QStringLiteral("HOW"), QStringLiteral("none")},
        {QStringLiteral("out"), QStringLiteral("Write the best gait here."), QStringLiteral("FILE")},
        {QStringLiteral("history"), QStringLiteral("Write the progress history as CSV."), QStringLiteral("FILE")},
        {QStringLiteral("checkpoint"), QStringLiteral("Save the state here after every iteration."), QStringLiteral("FILE")},
        {QStringLiteral("resume"), QStringLiteral("Continue from this checkpoint (and keep saving to it)."),
         QStringLiteral("FILE")},
        {QStringLiteral("progress"), QStringLiteral("Append one JSON line per iteration to FILE."), QStringLiteral("FILE")},
        {QStringLiteral("json"), QStringLiteral("Print a JSON summary.")},
    };
}

// Writes --out and --history; prints the problem and returns false on failure.
bool writeOutputs(const QCommandLineParser &parser, const OptimizationRun &run)
{
    if (parser.isSet(QStringLiteral("out"))) {
        if (auto saved = saveGaitFile(bestGait(run), parser.value(QStringLiteral("out")).toStdString()); !saved) {
            printError(saved.error());
            return false;
        }
    }
    if (parser.isSet(QStringLiteral("history")) && !writeTextFile(parser.value(QStringLiteral("history")), historyCsv(run))) {
        std::fprintf(stderr, "%s: cannot write the history\n", qPrintable(parser.value(QStringLiteral("history"))));
        return false;
    }
    return true;
}

// The run's summary: a JSON object with --json, else one line.
void printSummary(const OptimizationRun &run, const OptimizationRequest &asked, bool finished, bool json)
{
    const OptimizerStats stats = run.optimizer().stats();
    const double elapsed = run.history().empty() ? 0 : run.history().back().elapsedSeconds;
    if (json) {
        QJsonObject out{
            {QStringLiteral("robot"), QString::fromStdString(run.problem().organism().name())},
            {QStringLiteral("cpg"), QString::fromUtf8(cpgKindName(run.problem().kind()).data())},
            {QStringLiteral("method"), QString::fromStdString(run.method())},
            {QStringLiteral("seed"), QString::number(run.seed())},
            {QStringLiteral("best_fitness"), stats.bestFitness},
            {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
            {QStringLiteral("request"), asked.toJson()},
            {QStringLiteral("true_evaluations"), static_cast<double>(run.trueEvaluations())},
            {QStringLiteral("estimated_evaluations"), static_cast<double>(stats.estimatedEvaluations)},
            {QStringLiteral("iterations"), run.iteration()},
            {QStringLiteral("elapsed_seconds"), elapsed},
            {QStringLiteral("finished"), finished},
            {QStringLiteral("settings"), QString::fromStdString(run.settingsText())},
            {QStringLiteral("best_parameters"),
             toJson(stats.best.size() > 0 ? run.problem().cpgParameters(stats.best) : stats.best)},
        };
        if (const auto &ranges = run.problem().ranges()) {
            QJsonObject record = ranges->toJson();
            record.insert(QStringLiteral("drawn"), drawnPhysicsToJson(*ranges, run.problem().drawnPhysics()));
            out.insert(QStringLiteral("sim_ranges"), record);
        }
        std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
    } else {
        std::printf("%s %s on %s: best fitness %.6f after %d iterations, %lld true evaluations (%lld estimated), %.1f s\n",
                    run.method().c_str(), std::string(cpgKindName(run.problem().kind())).c_str(),
                    run.problem().organism().name().c_str(), stats.bestFitness, run.iteration(), run.trueEvaluations(),
                    stats.estimatedEvaluations, elapsed);
    }
}

} // namespace

int runOptimize(const QStringList &arguments)
{
    const QString verb = QStringLiteral("optimize");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Optimize a CPG for a robot. Progress shows on a terminal; with --checkpoint the state is saved after\n"
        "every iteration and on Ctrl-C, and --resume continues it to the same result as an uninterrupted run.\n"
        "Under mpirun or srun every rank simulates a share of each batch; rank 0 writes (docs/experiments.md)."));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOptions(optimizeOptions());
    parser.addOptions(physicsOptions());
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
#ifdef LOCO_HAVE_MPI
    // Under mpirun or srun every rank reads the same arguments; rank 0
    // optimizes and writes, every rank simulates a share of each batch.
    std::unique_ptr<MpiSession> mpi;
    if (launchedByMpi())
        mpi = std::make_unique<MpiSession>();
    auto request = readRequest(parser, verb);
    if (mpi && !mpi->allAgree(request.has_value())) {
        if (request && mpi->rank() == 0)
            std::fprintf(stderr, "loco optimize: another MPI rank could not read the robot or the options (above)\n");
        return BadInput;
    }
#else
    auto request = readRequest(parser, verb);
#endif
    if (!request)
        return BadInput;

    LocomotionProblem problem = std::move(request->problem);
    Evaluator evaluator(request->request.threads);
#ifdef LOCO_HAVE_MPI
    std::unique_ptr<MpiBatchSpreader> spreader;
    if (mpi && mpi->size() > 1) {
        const QByteArray identity =
            QJsonDocument(OptimizationRun::problemIdentity(problem)).toJson(QJsonDocument::Compact);
        if (!mpi->sameAsRankZero(identity.toStdString())) {
            if (mpi->rank() == 0)
                std::fprintf(stderr, "loco optimize: the MPI ranks read different robots or settings; every rank "
                                     "must see the same robot file\n");
            return BadInput;
        }
        spreader = std::make_unique<MpiBatchSpreader>(mpi->rank(), mpi->size());
        if (mpi->rank() != 0) {
            installInterruptionHandlers(); // rank 0 decides when to stop
            if (auto served = spreader->serve(problem, evaluator); !served) {
                std::fprintf(stderr, "loco optimize: %s\n", served.error().toString().c_str());
                mpi->abort(RuntimeFailure);
            }
            return Success;
        }
        evaluator.setSpreader(spreader.get());
        std::fprintf(stderr, "spreading every batch over %d MPI ranks\n", mpi->size());
    }
#endif
    const OptimizationRequest &asked = request->request;
    OptimizationRun run(std::move(problem), asked.method, asked.seed, asked.methodOptions());
    const QString resumePath = parser.value(QStringLiteral("resume"));
    const QString checkpointPath = parser.isSet(QStringLiteral("checkpoint")) ? parser.value(QStringLiteral("checkpoint"))
                                                                              : resumePath;
    if (!resumePath.isEmpty()) {
        const auto saved = loadCheckpointFile(resumePath.toStdString());
        const auto restored = saved ? run.restore(*saved) : Result<void>(saved.error());
        if (!restored) {
            std::fprintf(stderr, "%s: %s\n", qPrintable(resumePath), restored.error().message.c_str());
            return BadInput; // the file is left as it was
        }
    }

    QFile progressFile(parser.value(QStringLiteral("progress")));
    if (parser.isSet(QStringLiteral("progress"))) {
        const auto mode = resumePath.isEmpty() ? QIODevice::WriteOnly | QIODevice::Truncate : QIODevice::Append;
        if (!progressFile.open(mode | QIODevice::Text)) {
            std::fprintf(stderr, "%s: cannot write: %s\n", qPrintable(progressFile.fileName()),
                         qPrintable(progressFile.errorString()));
            return RuntimeFailure;
        }
    }

    installInterruptionHandlers();
    ProgressBar bar(stderr);
    std::string saveError;
    const bool finished = run.run(evaluator, asked.budget(), [&](const ProgressRecord &record) {
        if (!checkpointPath.isEmpty()) {
            if (auto saved = saveCheckpointFile(run.checkpoint(), checkpointPath.toStdString()); !saved) {
                saveError = checkpointPath.toStdString() + ": " + saved.error().message;
                return false;
            }
        }
        if (progressFile.isOpen()) {
            progressFile.write(QJsonDocument(record.toJson()).toJson(QJsonDocument::Compact) + '\n');
            progressFile.flush();
        }
        bar.show(record, asked.iterations, asked.evaluations);
        return !interruptionRequested();
    });
    bar.finish();
    if (!saveError.empty()) {
        std::fprintf(stderr, "%s\n", saveError.c_str());
        return RuntimeFailure;
    }

    if (!writeOutputs(parser, run))
        return RuntimeFailure;
    printSummary(run, asked, finished, parser.isSet(QStringLiteral("json")));
    if (!finished) {
        std::fprintf(stderr, "interrupted after iteration %d%s\n", run.iteration(),
                     checkpointPath.isEmpty() ? "" : qPrintable(QStringLiteral("; continue with --resume ") + checkpointPath));
        return RuntimeFailure;
    }
    return Success;
}

} // namespace loco::cli
