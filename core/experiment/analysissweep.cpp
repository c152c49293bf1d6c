// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysissweep.h"

#include "experiment/analysiscsv.h"
#include "experiment/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace loco {

namespace {

using analysis::OrderKey;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct RowRuns
{
    std::vector<std::pair<std::string, SweptValue>> coordinates;
    std::vector<const AnalysisRun *> runs;
};

struct SeriesRuns
{
    std::string name;
    std::string robot;
    std::string cpg;
    std::string method;
    std::string context;
    std::map<OrderKey, RowRuns> rows;
};

std::vector<double> collect(const std::vector<const AnalysisRun *> &runs, double AnalysisRun::*field)
{
    std::vector<double> values;
    for (const AnalysisRun *run : runs)
        values.push_back(run->*field);
    return values;
}

std::vector<double> evaluations(const std::vector<const AnalysisRun *> &runs)
{
    std::vector<double> values;
    for (const AnalysisRun *run : runs)
        values.push_back(static_cast<double>(run->trueEvaluations));
    return values;
}

std::string coordinatesText(const std::vector<std::pair<std::string, SweptValue>> &coordinates)
{
    std::string text;
    for (const auto &[key, value] : coordinates)
        text += (text.empty() ? "" : " ") + key + "=" + value.text;
    return text;
}

} // namespace

AnalysisSweep analyseSweep(const AnalysisStudy &study)
{
    AnalysisSweep sweep;
    sweep.pMin = study.options.pMin;
    for (const auto &[name, values] : study.settings) {
        if (study.baseline.count(name))
            sweep.keys.push_back(name);
    }
    const bool haveBaseline = !sweep.keys.empty();
    std::vector<std::string> context;
    for (const std::string &name : analysis::variedSettings(study)) {
        if (!study.baseline.count(name)) {
            if (haveBaseline)
                context.push_back(name);
            else
                sweep.keys.push_back(name); // no baseline: everything varied is an axis, without t-tests
        }
    }

    std::map<OrderKey, SeriesRuns> series;
    for (const AnalysisRun &run : study.runs) {
        OrderKey seriesKey{analysis::robotOrder(study, run), analysis::listOrder(study.cpgs, run.cpg),
                           analysis::listOrder(study.methods, run.method)};
        for (const std::string &name : context)
            seriesKey.push_back(analysis::settingOrder(study, name, run.setting(name)));
        SeriesRuns &s = series[seriesKey];
        s.robot = run.robotName;
        s.cpg = run.cpg;
        s.method = run.method;
        s.context = analysis::settingsText(run, context);
        s.name = s.robot + " " + s.cpg + " " + s.method + (s.context.empty() ? "" : " " + s.context);
        OrderKey rowKey;
        std::vector<std::pair<std::string, SweptValue>> coordinates;
        for (const std::string &name : sweep.keys) {
            rowKey.push_back(analysis::settingOrder(study, name, run.setting(name)));
            coordinates.emplace_back(name, run.setting(name));
        }
        RowRuns &row = s.rows[rowKey];
        row.coordinates = coordinates;
        row.runs.push_back(&run);
    }

    for (const auto &[seriesKey, s] : series) {
        const RowRuns *baseline = nullptr;
        if (haveBaseline) {
            for (const auto &[rowKey, row] : s.rows) {
                const bool isBaseline = std::all_of(row.coordinates.begin(), row.coordinates.end(), [&](const auto &c) {
                    return study.baseline.at(c.first) == c.second;
                });
                if (isBaseline)
                    baseline = &row;
            }
        }
        const std::vector<double> baseBest = baseline ? collect(baseline->runs, &AnalysisRun::bestFitness)
                                                      : std::vector<double>{};
        const double baseSeconds = baseline ? stats::mean(collect(baseline->runs, &AnalysisRun::wallSeconds)) : kNaN;
        const double baseEvaluations = baseline ? stats::mean(evaluations(baseline->runs)) : kNaN;

        const std::size_t first = sweep.rows.size();
        for (const auto &[rowKey, row] : s.rows) {
            SweepRow r;
            r.series = s.name;
            r.robot = s.robot;
            r.cpg = s.cpg;
            r.method = s.method;
            r.context = s.context;
            r.coordinates = row.coordinates;
            const std::vector<double> best = collect(row.runs, &AnalysisRun::bestFitness);
            r.n = static_cast<int>(best.size());
            r.meanBest = stats::mean(best);
            r.sdBest = stats::sampleStdDev(best);
            r.meanSeconds = stats::mean(collect(row.runs, &AnalysisRun::wallSeconds));
            r.meanTrueEvaluations = stats::mean(evaluations(row.runs));
            r.relativeTime = baseline ? r.meanSeconds / baseSeconds : kNaN;
            r.relativeEvaluations = baseline ? r.meanTrueEvaluations / baseEvaluations : kNaN;
            r.baseline = baseline == &row;
            if (baseline) {
                const stats::WelchResult welch = stats::welchTTest(best, baseBest);
                r.t = welch.t;
                r.df = welch.df;
                r.pValue = welch.pValue;
            } else {
                r.t = r.df = r.pValue = kNaN;
            }
            sweep.rows.push_back(r);
        }
        if (!baseline)
            continue;

        // Table 4.1's rule: of the settings still "statistically equal" to
        // the baseline (p >= pMin) that save time, the fastest; ties go to
        // the higher p-value.
        SweepChoice choice;
        choice.series = s.name;
        choice.robot = s.robot;
        choice.cpg = s.cpg;
        choice.method = s.method;
        choice.context = s.context;
        const SweepRow *chosen = nullptr;
        for (std::size_t i = first; i < sweep.rows.size(); ++i) {
            const SweepRow &r = sweep.rows[i];
            if (r.baseline || !(r.pValue >= sweep.pMin) || !(r.relativeTime < 1))
                continue;
            if (!chosen || r.relativeTime < chosen->relativeTime
                || (r.relativeTime == chosen->relativeTime && r.pValue > chosen->pValue))
                chosen = &r;
        }
        choice.fellBack = chosen == nullptr;
        if (!chosen) {
            for (std::size_t i = first; i < sweep.rows.size(); ++i) {
                if (sweep.rows[i].baseline)
                    chosen = &sweep.rows[i];
            }
        }
        choice.setting = coordinatesText(chosen->coordinates);
        choice.pValue = chosen->pValue;
        choice.relativeTime = chosen->relativeTime;
        sweep.choices.push_back(choice);
    }
    return sweep;
}

std::string sweepCsv(const AnalysisSweep &sweep)
{
    using analysis::csvField;
    using analysis::csvNumber;
    std::string csv = "robot,cpg,method,context";
    for (const std::string &key : sweep.keys)
        csv += "," + csvField(key);
    csv += ",n,mean_best,sd_best,mean_wall_seconds,relative_time,mean_true_evaluations,relative_evaluations,baseline,"
           "welch_t,welch_df,p_value\n";
    for (const SweepRow &r : sweep.rows) {
        csv += csvField(r.robot) + "," + csvField(r.cpg) + "," + csvField(r.method) + "," + csvField(r.context);
        for (const auto &[key, value] : r.coordinates)
            csv += "," + csvField(value.text);
        csv += "," + std::to_string(r.n) + "," + csvNumber(r.meanBest) + "," + csvNumber(r.sdBest) + ","
               + csvNumber(r.meanSeconds) + "," + csvNumber(r.relativeTime) + "," + csvNumber(r.meanTrueEvaluations)
               + "," + csvNumber(r.relativeEvaluations) + "," + (r.baseline ? "1" : "0") + "," + csvNumber(r.t) + ","
               + csvNumber(r.df) + "," + csvNumber(r.pValue) + "\n";
    }
    return csv;
}

std::string sweepChoiceCsv(const AnalysisSweep &sweep)
{
    using analysis::csvField;
    using analysis::csvNumber;
    std::string csv = "robot,cpg,method,context,chosen,p_value,relative_time,fell_back_to_baseline\n";
    for (const SweepChoice &c : sweep.choices) {
        csv += csvField(c.robot) + "," + csvField(c.cpg) + "," + csvField(c.method) + "," + csvField(c.context) + ","
               + csvField(c.setting) + "," + csvNumber(c.pValue) + "," + csvNumber(c.relativeTime) + ","
               + (c.fellBack ? "1" : "0") + "\n";
    }
    return csv;
}

} // namespace loco
