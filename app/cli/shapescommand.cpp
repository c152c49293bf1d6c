// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapescommand.h"

#include "atomicfile.h"
#include "boundedfile.h"
#include "clisupport.h"
#include "exitcode.h"
#include "interruption.h"
#include "physicsoptions.h"
#include "shapes/shapeenumeration.h"
#include "shapes/shapesearch.h"
#include "shapes/shapesearchjson.h"
#include "shapesoutput.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>

#ifdef LOCO_HAVE_MPI
#include "mpisession.h"
#include "mpishapespreader.h"
#endif

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <unistd.h>

namespace loco::cli {

namespace {

constexpr double kDefaultMinutes = 15;

struct ShapesInput
{
    ShapeSearchSettings settings;
    int threads = 0;
    QString out;
    bool resume = false;
    int count = 0; // --count N: print the table of N and stop
};

QList<QCommandLineOption> shapesOptions()
{
    auto o = [](const char *name, const char *help, const char *value = nullptr, const char *fallback = nullptr) {
        QCommandLineOption option(QString::fromLatin1(name), QString::fromUtf8(help));
        if (value)
            option.setValueName(QString::fromLatin1(value));
        if (fallback)
            option.setDefaultValue(QString::fromLatin1(fallback));
        return option;
    };
    return {
        o("modules", "The most modules a shape has, 1..64 (required).", "N"),
        o("min-modules", "The fewest (default: --modules, every shape has N).", "K"),
        o("orientations", "Allowed module orientations as grid characters, e.g. '><^v', or all (default all).",
          "CHARS", "all"),
        o("start", "Start from this robot: the first shape scored and a parent.", "GRID"),
        o("minutes", "Stop after this many minutes, at the end of a shape's budget (default 15 when --evaluations "
                     "is not given).",
          "M"),
        o("evaluations", "Stop after this many true evaluations over all shapes.", "TOTAL"),
        o("first-budget", "True evaluations of every new shape's gait search (default 125).", "B"),
        o("final-budget", "The largest budget successive halving doubles up to (default 2000).", "B"),
        o("drop-below", "A shape whose healthy Δx stays under this many module lengths at its first budget is "
                        "dropped (default 0.25).",
          "L"),
        o("population", "New shapes per generation (default 16).", "P"),
        o("failures", "none, or single: score under every single stuck-at-0 failure too (default none).", "WHICH",
          "none"),
        o("aggregate", "With --failures single: worst or mean over the failures (default worst).", "HOW", "worst"),
        o("failure-weight", "With --failures single: the failures' share of the score, 0..1 (default 0.5).", "W"),
        o("module-penalty", "Subtracted from the score per module (default 0).", "P"),
        o("cpg", "sine, nonlinear, fb-nonlinear or nonlinear-2s (default sine).", "KIND", "sine"),
        o("task", "forward, backward, rotate-left or rotate-right (default forward).", "TASK", "forward"),
        o("seconds", "Simulated seconds per evaluation (default 10).", "S"),
        o("seed", "Search seed; each shape's gait search has its own seed from it and the shape (default 1).", "S",
          "1"),
        o("threads", "Evaluation threads (default 0: all cores).", "T"),
        o("out", "Write the shapes, ranking, gallery and state here (required).", "DIR"),
        o("resume", "Continue the search in DIR/search.json (same options; the limits may differ)."),
        o("count", "Print how many shapes and robots there are of N modules, and stop.", "N"),
    };
}

bool usageError(const QString &verb, const QString &message)
{
    printUsageError(verb, message);
    return false;
}

// A whole number option, or `fallback` when absent; false after printing.
bool wholeOption(const QCommandLineParser &parser, const QString &verb, const char *name, long long &value)
{
    const QString key = QString::fromLatin1(name);
    if (!parser.isSet(key))
        return true;
    bool ok = false;
    value = parser.value(key).toLongLong(&ok);
    if (!ok)
        return usageError(verb, QStringLiteral("--%1: expects a whole number, got '%2'").arg(key, parser.value(key)));
    return true;
}

bool realOption(const QCommandLineParser &parser, const QString &verb, const char *name, double &value)
{
    const QString key = QString::fromLatin1(name);
    if (!parser.isSet(key))
        return true;
    bool ok = false;
    value = parser.value(key).toDouble(&ok);
    if (!ok || !std::isfinite(value))
        return usageError(verb, QStringLiteral("--%1: expects a number, got '%2'").arg(key, parser.value(key)));
    return true;
}

std::optional<ShapesInput> readInput(const QCommandLineParser &parser, const QString &verb)
{
    ShapesInput in;
    ShapeSearchSettings &s = in.settings;
    if (!parser.positionalArguments().isEmpty()) {
        usageError(verb, QStringLiteral("takes no robot file (--start GRID gives a first shape)"));
        return std::nullopt;
    }
    auto orientations = OrientationSet::parse(parser.value(QStringLiteral("orientations")).toStdString());
    if (!orientations) {
        usageError(verb, QStringLiteral("--orientations: %1").arg(QString::fromStdString(orientations.error().message)));
        return std::nullopt;
    }
    s.orientations = *orientations;
    long long count = 0, modules = 0, minModules = 0, population = s.population, threads = 0;
    long long total = 0;
    double minutes = 0;
    if (!wholeOption(parser, verb, "count", count) || !wholeOption(parser, verb, "modules", modules)
        || !wholeOption(parser, verb, "min-modules", minModules) || !wholeOption(parser, verb, "population", population)
        || !wholeOption(parser, verb, "threads", threads) || !wholeOption(parser, verb, "evaluations", total)
        || !wholeOption(parser, verb, "first-budget", s.firstBudget)
        || !wholeOption(parser, verb, "final-budget", s.finalBudget) || !realOption(parser, verb, "minutes", minutes)
        || !realOption(parser, verb, "drop-below", s.dropBelow)
        || !realOption(parser, verb, "failure-weight", s.failureWeight)
        || !realOption(parser, verb, "module-penalty", s.modulePenalty)
        || !realOption(parser, verb, "seconds", s.seconds))
        return std::nullopt;
    if (parser.isSet(QStringLiteral("count"))) {
        if (count < 1 || count > 6) {
            usageError(verb, QStringLiteral("--count: must be 1..6 (six modules with every orientation already are "
                                            "56 million placements)"));
            return std::nullopt;
        }
        in.count = static_cast<int>(count);
        return in;
    }
    if (!parser.isSet(QStringLiteral("modules"))) {
        usageError(verb, QStringLiteral("--modules: is required (the most modules a shape has)"));
        return std::nullopt;
    }
    if (threads < 0 || threads > 4096) {
        usageError(verb, QStringLiteral("--threads: must be 0..4096"));
        return std::nullopt;
    }
    // Range checks of the counts happen in checkShapeSearchSettings; these
    // casts only keep an absurd value absurd.
    s.modules = static_cast<int>(std::clamp<long long>(modules, -1, 1000));
    s.minModules = parser.isSet(QStringLiteral("min-modules")) ? static_cast<int>(std::clamp<long long>(minModules, -1, 1000))
                                                                : 0;
    if (parser.isSet(QStringLiteral("min-modules")) && s.minModules < 1) {
        usageError(verb, QStringLiteral("--min-modules: must be 1..--modules"));
        return std::nullopt;
    }
    s.population = static_cast<int>(std::clamp<long long>(population, -1, 1000000));
    in.threads = static_cast<int>(threads);
    s.totalEvaluations = total;
    if (parser.isSet(QStringLiteral("evaluations")) && total < 1) {
        usageError(verb, QStringLiteral("--evaluations: must be a whole number >= 1"));
        return std::nullopt;
    }
    s.minutes = parser.isSet(QStringLiteral("minutes")) ? minutes
                : parser.isSet(QStringLiteral("evaluations")) ? 0
                                                              : kDefaultMinutes;
    if (parser.isSet(QStringLiteral("minutes")) && !(minutes > 0)) {
        usageError(verb, QStringLiteral("--minutes: must be a number > 0"));
        return std::nullopt;
    }
    s.failures = parser.value(QStringLiteral("failures")).toStdString();
    const QString aggregate = parser.value(QStringLiteral("aggregate"));
    if (aggregate != QLatin1String("worst") && aggregate != QLatin1String("mean")) {
        usageError(verb, QStringLiteral("--aggregate: must be worst or mean, not '%1'").arg(aggregate));
        return std::nullopt;
    }
    s.worstFailure = aggregate == QLatin1String("worst");
    const auto kind = cpgKindFromName(parser.value(QStringLiteral("cpg")).toStdString());
    if (!kind) {
        usageError(verb, QStringLiteral("--cpg: must be sine, nonlinear, fb-nonlinear or nonlinear-2s"));
        return std::nullopt;
    }
    s.kind = *kind;
    const auto task = taskFromName(parser.value(QStringLiteral("task")).toStdString());
    if (!task) {
        usageError(verb, QStringLiteral("--task: must be forward, backward, rotate-left or rotate-right"));
        return std::nullopt;
    }
    s.task = *task;
    bool seedOk = false;
    s.seed = parser.value(QStringLiteral("seed")).toULongLong(&seedOk);
    if (!seedOk) {
        usageError(verb, QStringLiteral("--seed: must be a non-negative integer"));
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("physics-ranges"))) {
        usageError(verb, QStringLiteral("--physics-ranges: a shape search runs under one physics"));
        return std::nullopt;
    }
    if (!applyPhysicsOptions(parser, verb, s.sim, s.weights))
        return std::nullopt;
    if (parser.isSet(QStringLiteral("start"))) {
        auto start = loadOrganism(parser.value(QStringLiteral("start")));
        if (!start)
            return std::nullopt;
        s.start = std::move(*start);
    }
    if (auto valid = checkShapeSearchSettings(s); !valid) {
        QString option = QString::fromStdString(valid.error().file);
        if (option.startsWith(QLatin1String("--sim.")) || option == QLatin1String("--weights"))
            option = optionForKey(option.mid(2).toStdString());
        usageError(verb, option + QStringLiteral(": ") + QString::fromStdString(valid.error().message));
        return std::nullopt;
    }
    in.out = parser.value(QStringLiteral("out"));
    if (in.out.isEmpty()) {
        usageError(verb, QStringLiteral("--out: is required (the directory for the results)"));
        return std::nullopt;
    }
    in.resume = parser.isSet(QStringLiteral("resume"));
    return in;
}

// Free footprints with their robots, under all orientations and the given ones.
int printCounts(int modules, const OrientationSet &given, Task task)
{
    const ShapeSymmetry symmetry = symmetryFor(task);
    const ShapeCounts all = countShapes(modules, OrientationSet::all(), symmetry);
    const bool other = !(given == OrientationSet::all());
    const ShapeCounts mine = other ? countShapes(modules, given, symmetry) : all;
    std::printf("%d modules: %lld fixed footprints, %lld free footprints (%s)\n", modules, all.fixedFootprints,
                all.freeFootprints, symmetry == ShapeSymmetry::AlongAxis ? "same robot: rotate 180, mirrors"
                                                                         : "same robot: the rotations");
    std::printf("%-12s %14s %12s\n", "orientations", "placements", "robots");
    std::printf("%-12s %14lld %12lld\n", "all", all.placements, all.robots);
    if (other)
        std::printf("%-12s %14lld %12lld\n", given.text().c_str(), mine.placements, mine.robots);
    std::printf("\nrobots per free footprint:\n");
    for (std::size_t i = 0; i < all.perFootprint.size(); ++i) {
        QString key = QString::fromStdString(all.perFootprint[i].footprint).trimmed();
        key.replace(QLatin1Char('\n'), QLatin1Char('/'));
        if (other)
            std::printf("  %-20s %10lld %10lld\n", qPrintable(key), all.perFootprint[i].robots,
                        i < mine.perFootprint.size() ? mine.perFootprint[i].robots : 0);
        else
            std::printf("  %-20s %10lld\n", qPrintable(key), all.perFootprint[i].robots);
    }
    return Success;
}

// One self-overwriting status line on a terminal; silent elsewhere.
void showProgress(const ShapeSearchEvent &e, bool terminal)
{
    if (!terminal)
        return;
    if (e.evaluationsTotal > 0)
        std::fprintf(stderr, "\r%d shapes  %lld/%lld evaluations   ", e.shapesScored, e.evaluationsDone,
                     e.evaluationsTotal);
    else
        std::fprintf(stderr, "\r%d shapes  %lld evaluations   ", e.shapesScored, e.evaluationsDone);
    std::fflush(stderr);
}

void printTop(const ShapeSearch &search)
{
    std::printf("%-5s %-10s %-8s %10s %10s %12s %8s  %s\n", "rank", "shape", "modules", "score", "dx_m",
                "worst_dx_m", "budget", "origin");
    int rank = 0;
    for (const ShapeResult *s : search.ranking()) {
        if (++rank > 10)
            break;
        std::printf("%-5d %-10s %-8d %10.4f %10.4f %12s %8lld  %s%s\n", rank, s->organism.name().c_str(),
                    s->organism.moduleCount(), s->score, s->healthyDx,
                    s->worstFailureDx ? QString::number(*s->worstFailureDx, 'f', 4).toUtf8().constData() : "-",
                    s->budget, s->origin.c_str(), s->dropped ? " (dropped)" : "");
    }
}

Result<void> saveState(const QString &path, const ShapeSearch &search)
{
    return writeFileAtomically(path, QJsonDocument(search.state()).toJson(QJsonDocument::Compact));
}

} // namespace

int runShapes(const QStringList &arguments)
{
    const QString verb = QStringLiteral("shapes");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Search robot shapes of up to N modules, each with its own gait (the default gait search), budgets\n"
        "given by successive halving: every new shape a small budget, the better half twice it, ... Shapes\n"
        "that do not move are dropped. DIR gets shape-K.grid, shape-K.gait.json and shape-K.png per shape,\n"
        "ranking.csv, ranking.json, index.html (a gallery) and search.json, the state written after every\n"
        "scored shape: Ctrl-C keeps it and --resume continues to the same ranking (docs/shapes.md).\n"
        "Under mpirun or srun every rank simulates a share of each batch; rank 0 writes."));
    parser.addOptions(shapesOptions());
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
            std::fprintf(stderr, "loco shapes: another MPI rank could not read the options (above)\n");
        return BadInput;
    }
#else
    auto input = readInput(parser, verb);
#endif
    if (!input)
        return BadInput;
    if (input->count > 0) {
#ifdef LOCO_HAVE_MPI
        if (mpi && mpi->rank() != 0)
            return Success;
#endif
        return printCounts(input->count, input->settings.orientations, input->settings.task);
    }
    const ShapeSearchSettings &settings = input->settings;
    Evaluator evaluator(input->threads);
#ifdef LOCO_HAVE_MPI
    std::unique_ptr<MpiShapeSpreader> spreader;
    if (mpi && mpi->size() > 1) {
        const QByteArray identity = QJsonDocument(shapeSearchSettingsToJson(settings)).toJson(QJsonDocument::Compact);
        if (!mpi->sameAsRankZero(identity.toStdString())) {
            if (mpi->rank() == 0)
                std::fprintf(stderr, "loco shapes: the MPI ranks read different settings; every rank must see the "
                                     "same options and files\n");
            return BadInput;
        }
        spreader = std::make_unique<MpiShapeSpreader>(mpi->rank(), mpi->size(), settings);
        if (mpi->rank() != 0) {
            installInterruptionHandlers(); // rank 0 decides when to stop
            if (auto served = spreader->serve(evaluator); !served) {
                std::fprintf(stderr, "loco shapes: %s\n", served.error().toString().c_str());
                mpi->abort(RuntimeFailure);
            }
            return Success;
        }
        evaluator.setSpreader(spreader.get());
        std::fprintf(stderr, "spreading every batch over %d MPI ranks\n", mpi->size());
    }
#endif
    const QString dir = input->out;
    const QString statePath = QDir(dir).filePath(QStringLiteral("search.json"));
    if (!QDir().mkpath(dir)) {
        std::fprintf(stderr, "%s: cannot create the directory\n", qPrintable(dir));
        return RuntimeFailure;
    }
    ShapeSearch search(settings, evaluator);
    if (QFileInfo::exists(statePath) && !input->resume) {
        std::fprintf(stderr, "%s: a search is already there; --resume continues it, or give another --out\n",
                     qPrintable(statePath));
        return BadInput;
    }
    if (input->resume) {
        if (!QFileInfo::exists(statePath)) {
            std::fprintf(stderr, "nothing to continue (no %s): starting\n", qPrintable(statePath));
        } else {
            const auto bytes = readBoundedFile(statePath, files::kCheckpoint);
            if (!bytes) {
                printError(bytes.error());
                return BadInput;
            }
            QJsonParseError parseError;
            const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &parseError);
            const auto restored = doc.isObject() ? search.restore(doc.object())
                                                 : Result<void>(plainError("not a JSON object: "
                                                                           + parseError.errorString().toStdString()));
            if (!restored) {
                std::fprintf(stderr, "%s: %s\n", qPrintable(statePath), restored.error().message.c_str());
                return BadInput;
            }
            std::fprintf(stderr, "continuing %s: %zu shapes scored, %lld evaluations\n", qPrintable(statePath),
                         search.shapes().size(), search.evaluationsDone());
        }
    }
    std::fprintf(stderr, "candidates: %s; budgets", search.exhaustive() ? "every robot (they fit)" : "evolutionary");
    for (const long long b : search.levels())
        std::fprintf(stderr, " %lld", b);
    std::fputc('\n', stderr);

    installInterruptionHandlers();
    const bool terminal = isatty(fileno(stderr)) != 0;
    std::string saveError;
    const auto started = std::chrono::steady_clock::now();
    const bool finished = search.run([&](const ShapeSearchEvent &e) {
        showProgress(e, terminal);
        if (e.shape) {
            auto saved = writeShapeFiles(dir, *e.shape);
            if (saved)
                saved = saveState(statePath, search);
            if (!saved) {
                saveError = saved.error().toString();
                return false;
            }
        }
        return !interruptionRequested();
    });
    if (terminal)
        std::fputc('\n', stderr);
    if (!saveError.empty()) {
        std::fprintf(stderr, "%s\n", saveError.c_str());
        return RuntimeFailure;
    }
    if (auto saved = saveState(statePath, search); !saved) {
        printError(saved.error());
        return RuntimeFailure;
    }
    for (const Result<void> &written : {writeRanking(dir, search, finished), writeGallery(dir, search, finished)}) {
        if (!written) {
            printError(written.error());
            return RuntimeFailure;
        }
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    printTop(search);
    std::printf("%zu shapes, %lld true evaluations, %d promotions, %.1f s; wrote %s\n", search.shapes().size(),
                search.evaluationsDone(), search.promotions(), elapsed, qPrintable(dir));
    if (!finished) {
        std::fprintf(stderr, "interrupted; the search so far is kept in %s: continue with the same options and "
                             "--resume\n",
                     qPrintable(statePath));
        return RuntimeFailure;
    }
    return Success;
}

} // namespace loco::cli
