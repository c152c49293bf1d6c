// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Parameter sweeps (thesis 4.3.1, Figs. 4.5–4.7, Table 4.1): per setting,
// the mean best fitness, Welch's t-test against the baseline setting and
// the computation time relative to the baseline; the chosen setting per
// robot, CPG and method.

#include "experiment/analysisstudy.h"

#include <string>
#include <vector>

namespace loco {

// One setting combination of one series.
struct SweepRow
{
    std::string series; // robot, cpg, method and the swept settings not in the baseline
    std::string robot;
    std::string cpg;
    std::string method;
    std::string context; // "vmax=0.2" etc.: the other swept settings; "" when none
    std::vector<std::pair<std::string, SweptValue>> coordinates; // the baseline keys' values
    int n = 0;
    double meanBest = 0;
    double sdBest = 0;
    double meanSeconds = 0;      // wall-clock seconds per run
    double relativeTime = 0;     // meanSeconds / the baseline's; NaN without baseline
    double meanTrueEvaluations = 0;
    double relativeEvaluations = 0;
    bool baseline = false;
    double t = 0;                // Welch, this row against the baseline row; NaN without
    double df = 0;
    double pValue = 0;
};

// The setting chosen for one series by the Table 4.1 rule.
struct SweepChoice
{
    std::string series;
    std::string robot;
    std::string cpg;
    std::string method;
    std::string context;
    std::string setting;    // "r_min=0.8" (all baseline keys)
    double pValue = 0;
    double relativeTime = 1;
    bool fellBack = false;  // no setting met the rule: the baseline is kept
};

// The whole sweep analysis.
struct AnalysisSweep
{
    std::vector<std::string> keys; // the baseline keys: the swept axis first
    std::vector<SweepRow> rows;    // series in spec order, rows in spec order of the settings
    std::vector<SweepChoice> choices;
    double pMin = 0.4;
};

// Groups the finished runs of a sweep study and computes every row and choice.
AnalysisSweep analyseSweep(const AnalysisStudy &study);

// CSV tables: tables/sweep.csv and tables/sweep_choice.csv.
std::string sweepCsv(const AnalysisSweep &sweep);
std::string sweepChoiceCsv(const AnalysisSweep &sweep);

} // namespace loco
