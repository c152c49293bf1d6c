// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Method comparisons (thesis 4.3.2, Figs. 4.8–4.10): the best fitness so far
// of every run at evenly spaced true-evaluation counts, summarised as box
// plots per method; median curves; the evaluations each method needs for
// its median to reach a target fitness.

#include "experiment/analysisstudy.h"
#include "experiment/statistics.h"

#include <optional>
#include <string>
#include <vector>

namespace loco {

// One box: a method's runs at one evaluation count.
struct ComparisonBox
{
    std::string method;
    long long evaluations = 0;
    stats::BoxSummary box; // over the runs that had a result by then
    bool finished = false; // every run of the method had ended before: its final results (the thesis's light boxes)
};

// One point of a method's median curve.
struct ComparisonPoint
{
    std::string method;
    long long evaluations = 0;
    double median = 0;
};

// True evaluations a method needs for its median to reach a target.
struct ComparisonTarget
{
    std::string method;
    double target = 0;
    std::string source;                   // "spec", or "final median of METHOD"
    std::optional<long long> evaluations; // nullopt: not reached
};

// One robot, CPG and setting combination with the methods compared on it.
struct ComparisonGroup
{
    std::string name; // "snake5 sine" plus settings
    std::string slug;
    std::string robot;
    std::string cpg;
    std::string context;
    std::vector<std::string> methods; // spec order
    std::vector<int> runCounts;       // per method
    long long maxEvaluations = 0;     // the highest final true_evaluations of any run in the group
    std::vector<long long> bins;      // k * maxEvaluations / bins, k = 1..bins
    std::vector<ComparisonBox> boxes; // per bin, per method
    std::vector<ComparisonPoint> curve;
    std::vector<ComparisonTarget> targets;
};

struct AnalysisComparison
{
    std::vector<ComparisonGroup> groups;
};

// The median over runs of the best fitness so far at `evaluations`; a run
// with no result yet counts as -infinity. nullopt while over half have none.
std::optional<double> medianBestSoFar(const std::vector<const AnalysisRun *> &runs, long long evaluations);

// Groups the finished runs of a comparison study and computes boxes, curves and targets.
AnalysisComparison analyseComparison(const AnalysisStudy &study);

// CSV tables: tables/comparison_boxes.csv, comparison_median.csv, comparison_targets.csv.
std::string comparisonBoxesCsv(const AnalysisComparison &comparison);
std::string comparisonMedianCsv(const AnalysisComparison &comparison);
std::string comparisonTargetsCsv(const AnalysisComparison &comparison);

} // namespace loco
