// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// `loco report DIR`: reads a study directory, runs the analyses of its kind
// and writes DIR/tables/*.csv, DIR/figures/*.png|svg and a self-contained
// DIR/report.html. Needs a QApplication (QCustomPlot draws on QPixmap);
// under the offscreen platform no display is needed.

#include "result.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace loco {

// Overrides of the spec's "report" settings (command line).
struct StudyReportOptions
{
    std::optional<int> bins;
    std::optional<double> pMin;
};

// What a report run wrote.
struct StudyReportSummary
{
    int finishedRuns = 0;
    long long expectedRuns = 0;
    bool partial = false;
    QStringList figures; // base names in figures/
    QStringList tables;  // file names in tables/
};

// Writes the report; on failure `error` names the file, and `badInput` tells
// a malformed study (true) from a write failure (false).
std::optional<StudyReportSummary> writeStudyReport(const QString &dir, const StudyReportOptions &options, Error &error,
                                                   bool *badInput = nullptr);

// The shape of the experiment runner's onFinished hook.
Result<void> writeStudyReportHook(const QString &dir);

} // namespace loco
