// SPDX-License-Identifier: GPL-3.0-or-later
#include "experimentcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "experiment/localscheduler.h"
#include "experiment/runexecution.h"
#include "experiment/study.h"
#include "experiment/studydirectory.h"
#include "interruption.h"
#include "report/studyreport.h"

#ifdef LOCO_HAVE_MPI
#include "mpischeduler.h"
#include "mpisession.h"
#endif

#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace loco::cli {

namespace {

std::string duration(double seconds)
{
    const long long s = static_cast<long long>(seconds + 0.5);
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
    return buf;
}

// One line per finished run on stderr: id, result, cost, progress and ETA.
class RunProgress
{
public:
    RunProgress(std::size_t done, std::size_t total) : m_done(done), m_total(total), m_startDone(done) {}

    void finished(const RunResult &result)
    {
        ++m_done;
        const QJsonObject run = QJsonDocument::fromJson(result.runJson).object();
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        const double perRun = elapsed / double(m_done - m_startDone);
        std::fprintf(stderr, "[%zu/%zu] %s  best %.6f  %lld evaluations  %.1f s  ETA %s\n", m_done, m_total,
                     qPrintable(run.value(QStringLiteral("id")).toString()),
                     run.value(QStringLiteral("best_fitness")).toDouble(),
                     static_cast<long long>(run.value(QStringLiteral("true_evaluations")).toInteger()),
                     run.value(QStringLiteral("wall_seconds")).toDouble(),
                     duration(perRun * double(m_total - m_done)).c_str());
    }

    std::size_t done() const { return m_done; }

private:
    std::size_t m_done, m_total, m_startDone;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

} // namespace

int runStudy(const ExperimentOptions &options)
{
    int rank = 0, size = 1;
#ifdef LOCO_HAVE_MPI
    std::unique_ptr<MpiSession> mpi;
    if (launchedByMpi()) {
        mpi = std::make_unique<MpiSession>();
        rank = mpi->rank();
        size = mpi->size();
    }
    const auto agree = [&](int code) { return mpi ? mpi->broadcast(code) : code; };
#else
    const auto agree = [](int code) { return code; };
#endif
    const bool writer = rank == 0; // only rank 0 prints and writes

    const auto study = Study::load(options.specPath.toStdString());
    if (!study) {
        if (writer) {
            for (const Error &e : study.error())
                printError(e);
        }
        return BadInput; // every rank fails the same way
    }

    std::optional<StudyDirectory> directory;
    int setup = Success;
    if (writer) {
        auto opened = options.resume ? StudyDirectory::resume(options.outDir, *study)
                                     : StudyDirectory::create(options.outDir, *study);
        if (opened) {
            directory = std::move(*opened);
        } else {
            std::fprintf(stderr, "loco experiment: %s\n", opened.error().toString().c_str());
            setup = BadInput;
        }
    }
    if (const int code = agree(setup); code != Success)
        return code;

    const std::vector<PlannedRun> &runs = study->runs();
    std::vector<std::size_t> pending;
    if (writer) {
        for (const PlannedRun &run : runs) {
            if (!directory->isFinished(run.index))
                pending.push_back(run.index);
        }
        std::fprintf(stderr, "study %s: %zu runs, %zu finished, %zu to run%s\n", study->spec().name.c_str(), runs.size(),
                     runs.size() - pending.size(), pending.size(),
                     size > 1 ? qPrintable(QStringLiteral(" on %1 MPI worker ranks").arg(size - 1)) : "");
    }

    installInterruptionHandlers();
    const int threads = options.threads.value_or(study->spec().threads.value_or(0));
    std::unique_ptr<Evaluator> evaluator; // made lazily: rank 0 of an MPI study runs nothing
    const RunExecutor execute = [&](std::size_t index, const std::function<bool()> &cancelled) {
        if (!evaluator)
            evaluator = std::make_unique<Evaluator>(threads);
        return executeRun(*study, runs[index], *evaluator, cancelled);
    };
    RunProgress progress(runs.size() - pending.size(), runs.size());
    const ResultSink sink = [&](const RunResult &result) -> Result<void> {
        if (auto written = directory->write(result); !written)
            return written;
        progress.finished(result);
        return success();
    };

    std::unique_ptr<RunScheduler> scheduler;
#ifdef LOCO_HAVE_MPI
    if (size > 1)
        scheduler = std::make_unique<MpiScheduler>(rank, size);
#endif
    if (!scheduler)
        scheduler = std::make_unique<LocalScheduler>();
    const Result<RunScheduler::Outcome> outcome =
        scheduler->run(pending, execute, sink, [] { return interruptionRequested(); });
    if (!writer)
        return outcome ? Success : RuntimeFailure;

    if (!outcome) {
        std::fprintf(stderr, "loco experiment: %s\n", outcome.error().toString().c_str());
        return RuntimeFailure;
    }
    if (*outcome == RunScheduler::Outcome::Interrupted) {
        std::fprintf(stderr,
                     "interrupted: %zu of %zu runs finished (runs in flight were abandoned); continue with\n"
                     "  loco experiment %s --out %s --resume\n",
                     directory->finishedCount(), runs.size(), qPrintable(options.specPath), qPrintable(options.outDir));
        return RuntimeFailure;
    }
    std::printf("study %s: %zu runs finished in %s\n", study->spec().name.c_str(), runs.size(),
                qPrintable(options.outDir));
    if (options.onFinished) {
        if (const auto reported = options.onFinished(options.outDir); !reported) {
            std::fprintf(stderr, "loco experiment: %s\n", reported.error().toString().c_str());
            return RuntimeFailure;
        }
    }
    return Success;
}

int runExperiment(const QStringList &arguments)
{
    const QString verb = QStringLiteral("experiment");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Run a study: every run of a spec (robots x CPGs x methods x settings x repeats), each written to\n"
        "DIR/runs/<id>/ as it finishes. Ctrl-C abandons the runs in flight; --resume continues the study in DIR.\n"
        "Under mpirun or srun, rank 0 schedules and writes, the other ranks run (docs/experiments.md)."));
    parser.addPositionalArgument(QStringLiteral("spec"), QStringLiteral("Study spec (JSON)."), QStringLiteral("SPEC"));
    parser.addOptions({
        {QStringLiteral("out"), QStringLiteral("The study directory."), QStringLiteral("DIR")},
        {QStringLiteral("resume"), QStringLiteral("Continue the study in DIR, skipping its finished runs.")},
        {QStringLiteral("threads"), QStringLiteral("Evaluation threads per process (default: the spec's, else all cores)."),
         QStringLiteral("T")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1 || !parser.isSet(QStringLiteral("out"))) {
        printUsageError(verb, QStringLiteral("usage: loco experiment SPEC --out DIR [--resume] [--threads T]"));
        return BadInput;
    }
    bool bad = false;
    const auto threads = numberOption(parser, QStringLiteral("threads"), verb, bad);
    if (bad)
        return BadInput;
    if (threads && !(*threads >= 0 && *threads <= 256 && *threads == int(*threads))) {
        printUsageError(verb, QStringLiteral("--threads must be 0 (all cores) .. 256"));
        return BadInput;
    }
    ExperimentOptions options;
    options.specPath = parser.positionalArguments().front();
    options.outDir = parser.value(QStringLiteral("out"));
    options.resume = parser.isSet(QStringLiteral("resume"));
    if (threads)
        options.threads = static_cast<int>(*threads);
    options.onFinished = writeStudyReportHook; // report.html, tables and figures (widgets/report)
    return runStudy(options);
}

} // namespace loco::cli
