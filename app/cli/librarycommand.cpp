// SPDX-License-Identifier: GPL-3.0-or-later
#include "librarycommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "interruption.h"
#include "optim/gaitlibrarybuilder.h"
#include "optim/locomotionproblem.h"
#include "physicsoptions.h"

#include <QFile>
#include <QFileInfo>

#ifdef LOCO_HAVE_MPI
#include "mpibatchspreader.h"
#include "mpisession.h"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include <unistd.h>

namespace loco::cli {

namespace {

struct LibraryInput
{
    Organism organism;
    LibrarySettings settings;
    int threads = 0;
};

QList<QCommandLineOption> libraryOptions()
{
    return {
        {QStringLiteral("failures"), QStringLiteral("single: every single failure of each mode; pairs: every pair too "
                                                    "(default single)."),
         QStringLiteral("WHICH"), QStringLiteral("single")},
        {QStringLiteral("modes"), QStringLiteral("Failure modes, e.g. stuck=0,limp,weak=0.3 (default stuck=0)."),
         QStringLiteral("MODES"), QStringLiteral("stuck=0")},
        {QStringLiteral("evaluations"), QStringLiteral("True evaluations per scenario's gait (default 1000)."),
         QStringLiteral("N")},
        {QStringLiteral("robust-evaluations"),
         QStringLiteral("True evaluations of the robust gait (default: --evaluations times the scenarios, as "
                        "many candidates as each scenario's gait)."),
         QStringLiteral("N")},
        {QStringLiteral("cpg"), QString::fromStdString(cpgKindChoices()) + QStringLiteral(" (default sine)."),
         QStringLiteral("KIND"), QStringLiteral("sine")},
        {QStringLiteral("task"), QStringLiteral("forward, backward, rotate-left or rotate-right."), QStringLiteral("TASK"),
         QStringLiteral("forward")},
        {QStringLiteral("seconds"), QStringLiteral("Simulated seconds per evaluation (default 10)."), QStringLiteral("S")},
        {QStringLiteral("seed"), QStringLiteral("Library seed; each scenario's run has its own seed from it (default 1)."),
         QStringLiteral("S"), QStringLiteral("1")},
        {QStringLiteral("threads"), QStringLiteral("Evaluation threads (default 0: all cores)."), QStringLiteral("T")},
        {QStringLiteral("out"), QStringLiteral("Write the library here (required)."), QStringLiteral("LIB.json")},
        {QStringLiteral("resume"), QStringLiteral("Continue from LIB.json.partial (or LIB.json) built with the same options.")},
    };
}

// A whole number option in [low, high], or `fallback` when absent.
std::optional<long long> wholeOption(const QCommandLineParser &parser, const QString &name, const QString &verb,
                                     long long fallback, long long low, long long high, bool &bad)
{
    const auto value = numberOption(parser, name, verb, bad);
    if (!value)
        return fallback;
    if (*value != std::floor(*value) || *value < double(low) || *value > double(high)) {
        printUsageError(verb, QStringLiteral("--%1 must be a whole number %2..%3").arg(name).arg(low).arg(high));
        bad = true;
        return std::nullopt;
    }
    return static_cast<long long>(*value);
}

std::optional<LibraryInput> readInput(const QCommandLineParser &parser, const QString &verb)
{
    auto usage = [&](const QString &message) -> std::optional<LibraryInput> {
        printUsageError(verb, message);
        return std::nullopt;
    };
    if (parser.positionalArguments().size() != 1)
        return usage(QStringLiteral("usage: loco library ROBOT --failures single|pairs --out LIB.json"));
    if (!parser.isSet(QStringLiteral("out")) || parser.value(QStringLiteral("out")).isEmpty())
        return usage(QStringLiteral("--out LIB.json is required"));
    if (parser.isSet(QStringLiteral("physics-ranges")))
        return usage(QStringLiteral("--physics-ranges: a library is built under one physics (train across ranges "
                                    "with loco optimize)"));
    LibraryInput in;
    LibrarySettings &s = in.settings;
    s.failures = parser.value(QStringLiteral("failures")).toStdString();
    if (s.failures != "single" && s.failures != "pairs")
        return usage(QStringLiteral("--failures must be single or pairs"));
    auto modes = parseFailureModes(parser.value(QStringLiteral("modes")).toStdString());
    if (!modes)
        return usage(QStringLiteral("--modes:%1: %2").arg(modes.error().column).arg(QString::fromStdString(modes.error().message)));
    s.modes = std::move(*modes);
    const auto kind = cpgKindFromName(parser.value(QStringLiteral("cpg")).toStdString());
    if (!kind)
        return usage(QStringLiteral("--cpg must be %1").arg(QString::fromStdString(cpgKindChoices())));
    s.kind = *kind;
    const auto task = taskFromName(parser.value(QStringLiteral("task")).toStdString());
    if (!task)
        return usage(QStringLiteral("--task must be forward, backward, rotate-left or rotate-right"));
    s.task = *task;
    bool bad = false;
    const auto evaluations = wholeOption(parser, QStringLiteral("evaluations"), verb, 1000, 1, 1000000000, bad);
    const auto robust = wholeOption(parser, QStringLiteral("robust-evaluations"), verb, 0, 1, 1000000000, bad);
    const auto threads = wholeOption(parser, QStringLiteral("threads"), verb, 0, 0, 4096, bad);
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    if (bad)
        return std::nullopt;
    s.evaluationsPerScenario = *evaluations;
    s.robustEvaluations = *robust;
    in.threads = static_cast<int>(*threads);
    s.seconds = seconds.value_or(10.0);
    bool seedOk = false;
    s.seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk)
        return usage(QStringLiteral("--seed must be a non-negative integer"));
    if (!applyPhysicsOptions(parser, verb, s.sim, s.weights))
        return std::nullopt;
    auto organism = loadOrganism(parser.positionalArguments().front());
    if (!organism)
        return std::nullopt;
    if (auto valid = checkLibrarySettings(*organism, s); !valid) {
        // A request key ("--sim.friction") as the option that sets it ("--friction").
        QString option = QString::fromStdString(valid.error().file);
        if (option.startsWith(QLatin1String("--sim.")) || option == QLatin1String("--weights"))
            option = optionForKey(option.mid(2).toStdString());
        return usage(option + QLatin1Char(' ') + QString::fromStdString(valid.error().message));
    }
    in.organism = std::move(*organism);
    return in;
}

// What --resume continues: the partial file, else a finished library (then
// nothing is recomputed), else nothing. nullopt after printing a problem.
std::optional<std::optional<GaitLibrary>> resumeSource(const LibraryInput &in, const QString &out, const QString &partial)
{
    for (const QString &path : {partial, out}) {
        if (!QFileInfo::exists(path))
            continue;
        auto library = loadGaitLibraryFile(path.toStdString());
        const auto fits = library ? checkResumable(*library, in.organism, in.settings, path.toStdString())
                                  : Result<void>(library.error());
        if (!fits) {
            printError(fits.error());
            return std::nullopt;
        }
        std::fprintf(stderr, "continuing %s: %zu gaits done%s\n", qPrintable(path), library->entries.size(),
                     library->robust ? " and the robust gait" : "");
        return std::optional<GaitLibrary>(std::move(*library));
    }
    std::fprintf(stderr, "nothing to continue (no %s): starting\n", qPrintable(partial));
    return std::optional<GaitLibrary>();
}

// One self-overwriting status line on a terminal; silent elsewhere.
void showProgress(const LibraryProgress &p, bool terminal)
{
    if (!terminal)
        return;
    std::fprintf(stderr, "\r%d/%d %-24.24s %7lld/%lld evaluations  best %.5f   ", p.scenarioIndex + 1,
                 p.scenarioCount, p.scenario.c_str(), p.evaluationsDone, p.evaluationsTotal, p.bestFitness);
    std::fflush(stderr);
}

void printTable(const GaitLibrary &library, double seconds)
{
    std::printf("%-24s %12s %12s %12s\n", "scenario", "library", "healthy", "robust");
    double sum[3] = {0, 0, 0};
    double worst[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity()};
    int failed = 0;
    for (const GaitLibraryEntry &e : library.entries) {
        const double v[3] = {e.gait.fitness.value_or(0), e.healthyFitness.value_or(0), e.robustFitness.value_or(0)};
        const std::string name = e.scenario.isHealthy() ? std::string("healthy") : e.scenario.toString();
        std::printf("%-24s %12.6f %12.6f %12.6f\n", name.c_str(), v[0], v[1], v[2]);
        if (e.scenario.isHealthy())
            continue;
        ++failed;
        for (int k = 0; k < 3; ++k) {
            sum[k] += v[k];
            worst[k] = std::min(worst[k], v[k]);
        }
    }
    if (failed > 0)
        std::printf("%-24s %5.3f/%-6.3f %5.3f/%-6.3f %5.3f/%-6.3f\n", "failures: mean/worst", sum[0] / failed,
                    worst[0], sum[1] / failed, worst[1], sum[2] / failed, worst[2]);
    std::printf("fitness (Eq. 4.1, module lengths, %.0f s) under each scenario: its library gait, the healthy gait "
                "kept, the robust gait\n",
                seconds);
}

} // namespace

int runLibrary(const QStringList &arguments)
{
    const QString verb = QStringLiteral("library");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Build a gait library: for a robot, one gait per failure scenario (healthy first), each optimised for\n"
        "its scenario with the default method, and the robust gait trained on all of them (mean). Each gait is\n"
        "then scored under every scenario. After every finished gait the library so far is kept in\n"
        "LIB.json.partial; Ctrl-C keeps what is done and --resume continues to the same file.\n"
        "Under mpirun or srun every rank simulates a share of each batch; rank 0 writes (docs/gait-library.md)."));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOptions(libraryOptions());
    parser.addOptions(physicsOptions());
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
#ifdef LOCO_HAVE_MPI
    std::unique_ptr<MpiSession> mpi;
    if (launchedByMpi())
        mpi = std::make_unique<MpiSession>();
    auto input = readInput(parser, verb);
    if (mpi && !mpi->allAgree(input.has_value())) {
        if (input && mpi->rank() == 0)
            std::fprintf(stderr, "loco library: another MPI rank could not read the robot or the options (above)\n");
        return BadInput;
    }
#else
    auto input = readInput(parser, verb);
#endif
    if (!input)
        return BadInput;
    const LibrarySettings &settings = input->settings;
    Evaluator evaluator(input->threads);
#ifdef LOCO_HAVE_MPI
    std::unique_ptr<MpiBatchSpreader> spreader;
    if (mpi && mpi->size() > 1) {
        if (!mpi->sameAsRankZero(input->organism.contentHash() + librarySettingsText(input->organism, settings))) {
            if (mpi->rank() == 0)
                std::fprintf(stderr, "loco library: the MPI ranks read different robots or settings; every rank must "
                                     "see the same robot file\n");
            return BadInput;
        }
        spreader = std::make_unique<MpiBatchSpreader>(mpi->rank(), mpi->size());
        if (mpi->rank() != 0) {
            // Every gait of the library runs the same robot, CPG, task and
            // physics; only the scenarios differ, and they travel with each batch.
            const LocomotionProblem problem(input->organism, settings.kind,
                                            EvaluationSettings{settings.task, settings.weights, settings.seconds},
                                            settings.sim, FailureTraining());
            installInterruptionHandlers(); // rank 0 decides when to stop
            if (auto served = spreader->serve(problem, evaluator); !served) {
                std::fprintf(stderr, "loco library: %s\n", served.error().toString().c_str());
                mpi->abort(RuntimeFailure);
            }
            return Success;
        }
        evaluator.setSpreader(spreader.get());
        std::fprintf(stderr, "spreading every batch over %d MPI ranks\n", mpi->size());
    }
#endif
    const QString out = parser.value(QStringLiteral("out"));
    const QString partialPath = out + QStringLiteral(".partial");
    std::optional<GaitLibrary> resumeFrom;
    if (parser.isSet(QStringLiteral("resume"))) {
        auto source = resumeSource(*input, out, partialPath);
        if (!source)
            return BadInput; // the files are left as they were
        resumeFrom = std::move(*source);
    }

    installInterruptionHandlers();
    const bool terminal = isatty(fileno(stderr)) != 0;
    std::string saveError;
    std::size_t kept = resumeFrom ? resumeFrom->entries.size() : 0;
    const auto started = std::chrono::steady_clock::now();
    const std::optional<GaitLibrary> library = buildGaitLibrary(
        input->organism, settings, evaluator,
        [&](const LibraryProgress &p) {
            showProgress(p, terminal);
            if (p.finished) {
                if (auto saved = saveGaitLibraryFile(*p.finished, partialPath.toStdString()); !saved) {
                    saveError = saved.error().toString();
                    return false;
                }
                kept = p.finished->entries.size();
            }
            return !interruptionRequested();
        },
        resumeFrom ? &*resumeFrom : nullptr);
    if (terminal)
        std::fputc('\n', stderr);
    if (!saveError.empty()) {
        std::fprintf(stderr, "%s\n", saveError.c_str());
        return RuntimeFailure;
    }
    if (!library) {
        std::fprintf(stderr, "interrupted; %zu finished gaits are kept in %s: continue with the same options and "
                             "--resume\n",
                     kept, qPrintable(partialPath));
        return RuntimeFailure;
    }
    if (auto saved = saveGaitLibraryFile(*library, out.toStdString()); !saved) {
        printError(saved.error());
        return RuntimeFailure;
    }
    QFile::remove(partialPath);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    printTable(*library, settings.seconds);
    std::printf("%zu gaits and the robust gait, %lld true evaluations, %.1f s; wrote %s\n", library->entries.size(),
                library->provenance.trueEvaluations.value_or(0), elapsed, qPrintable(out));
    return Success;
}

} // namespace loco::cli
