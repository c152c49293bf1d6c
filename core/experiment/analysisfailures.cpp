// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysisfailures.h"

#include "experiment/analysiscsv.h"
#include "experiment/statistics.h"

#include <algorithm>
#include <limits>
#include <map>

namespace loco {

namespace {

using analysis::OrderKey;

struct ColumnRuns
{
    FailureColumn column;
    // (failed count, modules) -> fitness per run
    std::map<std::pair<int, std::string>, std::vector<double>> scenarios;
};

} // namespace

AnalysisFailures analyseFailures(const AnalysisStudy &study)
{
    std::vector<std::string> context;
    for (const std::string &name : analysis::variedSettings(study)) {
        if (name != "failures")
            context.push_back(name);
    }
    std::map<OrderKey, ColumnRuns> columns;
    std::map<std::pair<int, std::string>, bool> robots;
    for (const AnalysisRun &run : study.runs) {
        const SweptValue training = run.setting("failures");
        OrderKey key{analysis::robotOrder(study, run), analysis::listOrder(study.cpgs, run.cpg),
                     analysis::settingOrder(study, "failures", training), analysis::listOrder(study.methods, run.method)};
        for (const std::string &name : context)
            key.push_back(analysis::settingOrder(study, name, run.setting(name)));
        robots[analysis::robotOrder(study, run)] = true;
        ColumnRuns &c = columns[key];
        FailureColumn &column = c.column;
        column.robot = run.robotName;
        column.cpg = run.cpg;
        column.training = training.text.empty() ? std::string("none") : training.text;
        column.context = analysis::settingsText(run, context);
        if (study.methods.size() > 1)
            column.context = run.method + (column.context.empty() ? "" : " " + column.context);
        column.label = column.cpg + " / " + column.training + (column.context.empty() ? "" : " " + column.context);
        ++column.runs;
        for (const FailureRow &row : run.failures)
            c.scenarios[{row.failedCount, row.failedModules}].push_back(row.fitness);
    }

    AnalysisFailures result;
    result.maxFailed = study.maxFailed;
    for (const auto &[order, present] : robots)
        result.robots.push_back(order.second);
    for (auto &[key, c] : columns) {
        FailureColumn column = c.column;
        for (const auto &[scenario, values] : c.scenarios) {
            FailurePoint point;
            point.failedCount = scenario.first;
            point.modules = scenario.second;
            point.n = static_cast<int>(values.size());
            point.mean = stats::mean(values);
            point.sd = stats::sampleStdDev(values);
            column.points.push_back(point);
            result.maxFailed = std::max(result.maxFailed, point.failedCount);
        }
        for (std::size_t i = 0; i < column.points.size(); ++i) {
            const FailurePoint &p = column.points[i];
            const int index = static_cast<int>(i);
            auto [it, inserted] = column.worstByCount.emplace(p.failedCount, index);
            if (!inserted && p.mean < column.points[static_cast<std::size_t>(it->second)].mean)
                it->second = index;
            // The worst case is a failure's: healthy counts only when there is no failure scenario.
            const bool better = column.worst < 0
                                || (p.failedCount > 0
                                    && (column.points[static_cast<std::size_t>(column.worst)].failedCount == 0
                                        || p.mean < column.points[static_cast<std::size_t>(column.worst)].mean));
            if (better)
                column.worst = index;
        }
        result.columns.push_back(std::move(column));
    }
    return result;
}

std::string failuresCsv(const AnalysisFailures &failures)
{
    using analysis::csvField;
    using analysis::csvNumber;
    std::string csv = "robot,cpg,training,context,failed_count,failed_modules,runs,mean_fitness,sd_fitness\n";
    for (const FailureColumn &c : failures.columns) {
        for (const FailurePoint &p : c.points)
            csv += csvField(c.robot) + "," + csvField(c.cpg) + "," + csvField(c.training) + "," + csvField(c.context)
                   + "," + std::to_string(p.failedCount) + "," + csvField(p.modules) + "," + std::to_string(p.n) + ","
                   + csvNumber(p.mean) + "," + csvNumber(p.sd) + "\n";
    }
    return csv;
}

std::string failuresWorstCsv(const AnalysisFailures &failures)
{
    using analysis::csvField;
    using analysis::csvNumber;
    std::string csv = "robot,cpg,training,context,runs,healthy_mean,worst_failed_count,worst_failed_modules,worst_mean";
    for (int k = 1; k <= failures.maxFailed; ++k)
        csv += ",worst_mean_" + std::to_string(k) + "_failed";
    csv += "\n";
    for (const FailureColumn &c : failures.columns) {
        double healthy = std::numeric_limits<double>::quiet_NaN();
        if (const auto it = c.worstByCount.find(0); it != c.worstByCount.end())
            healthy = c.points[static_cast<std::size_t>(it->second)].mean;
        csv += csvField(c.robot) + "," + csvField(c.cpg) + "," + csvField(c.training) + "," + csvField(c.context) + ","
               + std::to_string(c.runs) + "," + csvNumber(healthy);
        if (c.worst >= 0) {
            const FailurePoint &w = c.points[static_cast<std::size_t>(c.worst)];
            csv += "," + std::to_string(w.failedCount) + "," + csvField(w.modules) + "," + csvNumber(w.mean);
        } else {
            csv += ",,,";
        }
        for (int k = 1; k <= failures.maxFailed; ++k) {
            const auto it = c.worstByCount.find(k);
            csv += "," + (it == c.worstByCount.end() ? std::string() : csvNumber(c.points[static_cast<std::size_t>(it->second)].mean));
        }
        csv += "\n";
    }
    return csv;
}

} // namespace loco
