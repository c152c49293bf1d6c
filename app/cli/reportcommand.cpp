// SPDX-License-Identifier: GPL-3.0-or-later
#include "reportcommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "report/studyreport.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include <cstdio>

namespace loco::cli {

int runReport(const QStringList &arguments)
{
    const QString verb = QStringLiteral("report");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Write DIR/report.html (self-contained), DIR/tables/*.csv and DIR/figures/*.png|svg for a study directory\n"
        "written by 'loco experiment'; a partial study is reported as such, with its count of finished runs."));
    parser.addPositionalArgument(QStringLiteral("dir"), QStringLiteral("Study directory."), QStringLiteral("DIR"));
    parser.addOptions({
        {QStringLiteral("bins"), QStringLiteral("Comparisons: evaluation bins of the box plots (default 20)."),
         QStringLiteral("N")},
        {QStringLiteral("p-min"), QStringLiteral("Sweeps: lowest Welch p-value a chosen setting may have (default 0.4)."),
         QStringLiteral("P")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1) {
        printUsageError(verb, QStringLiteral("usage: loco report DIR"));
        return BadInput;
    }
    bool bad = false;
    StudyReportOptions options;
    if (const auto bins = numberOption(parser, QStringLiteral("bins"), verb, bad)) {
        if (*bins < 1 || *bins != static_cast<int>(*bins)) {
            printUsageError(verb, QStringLiteral("--bins expects a whole number >= 1"));
            return BadInput;
        }
        options.bins = static_cast<int>(*bins);
    }
    if (const auto pMin = numberOption(parser, QStringLiteral("p-min"), verb, bad)) {
        if (*pMin < 0 || *pMin > 1) {
            printUsageError(verb, QStringLiteral("--p-min expects a number in [0, 1]"));
            return BadInput;
        }
        options.pMin = *pMin;
    }
    if (bad)
        return BadInput;
    const QString dir = parser.positionalArguments().front();
    if (!QFileInfo(dir).isDir()) {
        printError(Error{QDir::toNativeSeparators(dir).toStdString(), 0, 0, "not a directory"});
        return BadInput;
    }
    Error error;
    bool badInput = false;
    const auto summary = writeStudyReport(dir, options, error, &badInput);
    if (!summary) {
        printError(error);
        return badInput ? BadInput : RuntimeFailure;
    }
    std::printf("%s: %s study, %d of %lld runs finished; %lld figures, %lld tables\n",
                qPrintable(QDir(dir).filePath(QStringLiteral("report.html"))),
                summary->partial ? "partial" : "complete", summary->finishedRuns, summary->expectedRuns,
                static_cast<long long>(summary->figures.size()), static_cast<long long>(summary->tables.size()));
    return Success;
}

} // namespace loco::cli
