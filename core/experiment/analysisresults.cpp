// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysisresults.h"

#include "atomicfile.h"

#include <QDir>

namespace loco {

AnalysisResults analyseStudy(const AnalysisStudy &study)
{
    AnalysisResults results;
    if (study.kind == "sweep") {
        results.sweep = analyseSweep(study);
        results.tables.emplace_back("sweep.csv", sweepCsv(*results.sweep));
        results.tables.emplace_back("sweep_choice.csv", sweepChoiceCsv(*results.sweep));
    } else if (study.kind == "comparison") {
        results.comparison = analyseComparison(study);
        results.tables.emplace_back("comparison_boxes.csv", comparisonBoxesCsv(*results.comparison));
        results.tables.emplace_back("comparison_median.csv", comparisonMedianCsv(*results.comparison));
        results.tables.emplace_back("comparison_targets.csv", comparisonTargetsCsv(*results.comparison));
    } else if (study.kind == "failures") {
        results.failures = analyseFailures(study);
        results.tables.emplace_back("failures.csv", failuresCsv(*results.failures));
        results.tables.emplace_back("failures_worst.csv", failuresWorstCsv(*results.failures));
    }
    return results;
}

Result<void> writeAnalysisTables(const QString &dir, const AnalysisResults &results)
{
    const QString tables = QDir(dir).filePath(QStringLiteral("tables"));
    if (!QDir().mkpath(tables))
        return Error{QDir::toNativeSeparators(tables).toStdString(), 0, 0, "cannot create the folder"};
    for (const auto &[name, text] : results.tables) {
        const QString path = QDir(tables).filePath(QString::fromStdString(name));
        if (auto written = writeFileAtomically(QDir::toNativeSeparators(path), QByteArray::fromStdString(text)); !written)
            return written;
    }
    return success();
}

} // namespace loco
