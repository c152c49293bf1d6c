// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Failure studies (thesis 4.3.3, Figs. 4.11–4.13): per robot, CPG and
// training mode, the mean fitness over the repeated runs of the best gaits
// under every failure scenario, and the worst case per column.

#include "experiment/analysisstudy.h"

#include <map>
#include <string>
#include <vector>

namespace loco {

// One dot: one failure scenario, averaged over a column's runs.
struct FailurePoint
{
    std::string modules; // "" = healthy
    int failedCount = 0;
    int n = 0;           // runs that scored this scenario
    double mean = 0;
    double sd = 0;       // NaN for one run
};

// One column: a robot, CPG and training mode (plus other varied settings).
struct FailureColumn
{
    std::string robot;
    std::string cpg;
    std::string training; // the run's "failures" setting: none, all:K, random:K:N, ...
    std::string context;  // other varied settings, "" when none
    std::string label;    // "sine / all:1"
    int runs = 0;
    std::vector<FailurePoint> points; // healthy first, then by failed count and modules
    int worst = -1;                   // index of the lowest mean among failed scenarios (healthy if none)
    std::map<int, int> worstByCount;  // failed count -> index of its lowest mean
};

struct AnalysisFailures
{
    std::vector<std::string> robots; // figure order
    std::vector<FailureColumn> columns;
    int maxFailed = 0;
};

// Groups the finished runs of a failure study into columns.
AnalysisFailures analyseFailures(const AnalysisStudy &study);

// CSV tables: tables/failures.csv (every dot) and tables/failures_worst.csv.
std::string failuresCsv(const AnalysisFailures &failures);
std::string failuresWorstCsv(const AnalysisFailures &failures);

} // namespace loco
