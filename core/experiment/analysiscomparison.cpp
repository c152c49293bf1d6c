// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysiscomparison.h"

#include "experiment/analysiscsv.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace loco {

namespace {

using analysis::OrderKey;

struct GroupRuns
{
    ComparisonGroup group;
    std::map<std::pair<int, std::string>, std::vector<const AnalysisRun *>> methods;
};

long long finalEvaluations(const AnalysisRun &run)
{
    return run.history.empty() ? run.trueEvaluations : std::max(run.trueEvaluations, run.history.back().trueEvaluations);
}

// The first evaluation count at which the method's median reaches `target`:
// the median only changes where some run's history has a row.
std::optional<long long> evaluationsToReach(const std::vector<const AnalysisRun *> &runs, double target)
{
    std::set<long long> counts;
    for (const AnalysisRun *run : runs) {
        for (const HistoryRow &row : run->history)
            counts.insert(row.trueEvaluations);
    }
    for (long long e : counts) {
        const auto median = medianBestSoFar(runs, e);
        if (median && *median >= target)
            return e;
    }
    return std::nullopt;
}

} // namespace

std::optional<double> medianBestSoFar(const std::vector<const AnalysisRun *> &runs, long long evaluations)
{
    if (runs.empty())
        return std::nullopt;
    std::vector<double> values;
    for (const AnalysisRun *run : runs)
        values.push_back(run->bestSoFar(evaluations).value_or(-std::numeric_limits<double>::infinity()));
    std::sort(values.begin(), values.end());
    // Type 7 between the two middle values; -inf in either means "not yet".
    const double m = stats::median(values);
    if (!std::isfinite(m))
        return std::nullopt;
    return m;
}

AnalysisComparison analyseComparison(const AnalysisStudy &study)
{
    const std::vector<std::string> context = analysis::variedSettings(study);
    std::map<OrderKey, GroupRuns> groups;
    for (const AnalysisRun &run : study.runs) {
        OrderKey key{analysis::robotOrder(study, run), analysis::listOrder(study.cpgs, run.cpg)};
        for (const std::string &name : context)
            key.push_back(analysis::settingOrder(study, name, run.setting(name)));
        GroupRuns &g = groups[key];
        g.group.robot = run.robotName;
        g.group.cpg = run.cpg;
        g.group.context = analysis::settingsText(run, context);
        g.group.name = run.robotName + " " + run.cpg + (g.group.context.empty() ? "" : " " + g.group.context);
        g.methods[analysis::listOrder(study.methods, run.method)].push_back(&run);
    }

    AnalysisComparison comparison;
    const int bins = std::max(1, study.options.bins);
    const int points = std::max(2, study.options.curvePoints);
    for (auto &[key, g] : groups) {
        ComparisonGroup &group = g.group;
        group.slug = analysis::slug(group.name);
        std::vector<long long> methodEnd;
        for (const auto &[order, runs] : g.methods) {
            group.methods.push_back(order.second);
            group.runCounts.push_back(static_cast<int>(runs.size()));
            long long end = 0;
            for (const AnalysisRun *run : runs)
                end = std::max(end, finalEvaluations(*run));
            methodEnd.push_back(end);
            group.maxEvaluations = std::max(group.maxEvaluations, end);
        }
        // Bin edges: [0, the higher of the methods' evaluation counts] in
        // `bins` equal parts (rounded down to whole evaluations).
        for (int k = 1; k <= bins; ++k)
            group.bins.push_back(group.maxEvaluations * k / bins);
        for (long long e : group.bins) {
            std::size_t m = 0;
            for (const auto &[order, runs] : g.methods) {
                std::vector<double> values;
                for (const AnalysisRun *run : runs) {
                    if (const auto best = run->bestSoFar(e))
                        values.push_back(*best);
                }
                ComparisonBox box;
                box.method = order.second;
                box.evaluations = e;
                box.box = stats::boxSummary(values);
                box.finished = methodEnd[m] < e;
                group.boxes.push_back(box);
                ++m;
            }
        }
        for (const auto &[order, runs] : g.methods) {
            for (int i = 0; i <= points; ++i) {
                const long long e = group.maxEvaluations * i / points;
                if (const auto median = medianBestSoFar(runs, e))
                    group.curve.push_back({order.second, e, *median});
            }
        }
        // Targets: the spec's, then each method's final median, which answers
        // the thesis's "how long does A take to match B's result".
        std::vector<std::pair<double, std::string>> targets;
        for (double t : study.targets)
            targets.emplace_back(t, "spec");
        for (const auto &[order, runs] : g.methods) {
            if (const auto final = medianBestSoFar(runs, std::numeric_limits<long long>::max()))
                targets.emplace_back(*final, "final median of " + order.second);
        }
        for (const auto &[target, source] : targets) {
            for (const auto &[order, runs] : g.methods)
                group.targets.push_back({order.second, target, source, evaluationsToReach(runs, target)});
        }
        comparison.groups.push_back(std::move(group));
    }
    return comparison;
}

std::string comparisonBoxesCsv(const AnalysisComparison &comparison)
{
    using analysis::csvField;
    using analysis::csvNumber;
    std::string csv = "group,method,evaluations,n,min,lower_whisker,q1,median,q3,upper_whisker,max,finished\n";
    for (const ComparisonGroup &g : comparison.groups) {
        for (const ComparisonBox &b : g.boxes) {
            csv += csvField(g.name) + "," + csvField(b.method) + "," + std::to_string(b.evaluations) + ","
                   + std::to_string(b.box.n) + "," + csvNumber(b.box.minimum) + "," + csvNumber(b.box.lowerWhisker)
                   + "," + csvNumber(b.box.lowerQuartile) + "," + csvNumber(b.box.median) + ","
                   + csvNumber(b.box.upperQuartile) + "," + csvNumber(b.box.upperWhisker) + ","
                   + csvNumber(b.box.maximum) + "," + (b.finished ? "1" : "0") + "\n";
        }
    }
    return csv;
}

std::string comparisonMedianCsv(const AnalysisComparison &comparison)
{
    using analysis::csvField;
    std::string csv = "group,method,evaluations,median_best\n";
    for (const ComparisonGroup &g : comparison.groups) {
        for (const ComparisonPoint &p : g.curve)
            csv += csvField(g.name) + "," + csvField(p.method) + "," + std::to_string(p.evaluations) + ","
                   + analysis::csvNumber(p.median) + "\n";
    }
    return csv;
}

std::string comparisonTargetsCsv(const AnalysisComparison &comparison)
{
    using analysis::csvField;
    std::string csv = "group,method,target,source,evaluations\n";
    for (const ComparisonGroup &g : comparison.groups) {
        for (const ComparisonTarget &t : g.targets)
            csv += csvField(g.name) + "," + csvField(t.method) + "," + analysis::csvNumber(t.target) + ","
                   + csvField(t.source) + "," + (t.evaluations ? std::to_string(*t.evaluations) : std::string())
                   + "\n";
    }
    return csv;
}

} // namespace loco
