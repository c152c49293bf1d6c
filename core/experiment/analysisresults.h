// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Every analysis of one study, picked by the study's kind, and the CSV
// tables they write into DIR/tables/.

#include "result.h"
#include "experiment/analysiscomparison.h"
#include "experiment/analysisfailures.h"
#include "experiment/analysisstudy.h"
#include "experiment/analysissweep.h"

#include <optional>
#include <string>
#include <vector>

namespace loco {

struct AnalysisResults
{
    std::optional<AnalysisSweep> sweep;
    std::optional<AnalysisComparison> comparison;
    std::optional<AnalysisFailures> failures;
    std::vector<std::pair<std::string, std::string>> tables; // file name (in tables/) -> CSV text
};

// Runs the analyses of the study's kind and renders their tables.
AnalysisResults analyseStudy(const AnalysisStudy &study);

// Writes every table atomically into `dir`/tables/ (created when missing).
Result<void> writeAnalysisTables(const QString &dir, const AnalysisResults &results);

} // namespace loco
