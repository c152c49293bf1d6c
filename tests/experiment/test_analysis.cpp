// SPDX-License-Identifier: GPL-3.0-or-later
// The report's analyses on small study directories written here by hand,
// following the study-directory contract (docs/experiments.md).
#include "../support/resultsupport.h"
#include "experiment/analysisresults.h"
#include "experiment/analysisstudy.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace loco;
using loco::testsupport::errorOf;
using loco::testsupport::whyNot;
using loco::testsupport::succeeded;

namespace {

void writeFile(const QString &path, const std::string &text)
{
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly)) << path.toStdString();
    file.write(text.data(), static_cast<qint64>(text.size()));
}

std::string readFile(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll().toStdString() : std::string();
}

// A history whose best fitness is `best[i]` after `evaluations[i]` true evaluations.
std::string history(const std::vector<long long> &evaluations, const std::vector<double> &best)
{
    std::string csv = "iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds\n";
    for (std::size_t i = 0; i < evaluations.size(); ++i)
        csv += std::to_string(i + 1) + "," + std::to_string(evaluations[i]) + ",0," + std::to_string(best[i])
               + ",0,0," + std::to_string(i) + ",0\n";
    return csv;
}

struct RunSpec
{
    std::string id;
    std::string robot = "robots/snake3.grid";
    std::string cpg = "sine";
    std::string method = "pso";
    std::string settings = "{}"; // JSON object text
    int repeat = 0;
    double best = 0;
    double wallSeconds = 1;
    std::string historyCsv;
    std::string failuresCsv;
};

void writeRun(const QTemporaryDir &dir, const RunSpec &run)
{
    const QString folder = dir.filePath(QStringLiteral("runs/") + QString::fromStdString(run.id));
    std::string history = run.historyCsv;
    long long evaluations = 0;
    if (history.empty()) {
        history = ::history({20}, {run.best});
        evaluations = 20;
    }
    writeFile(folder + "/history.csv", history);
    if (!run.failuresCsv.empty())
        writeFile(folder + "/failures.csv", run.failuresCsv);
    writeFile(folder + "/run.json",
              "{\"id\":\"" + run.id + "\",\"group\":\"g\",\"robot\":\"" + run.robot + "\",\"robot_hash\":\"00\",\"cpg\":\""
                  + run.cpg + "\",\"method\":\"" + run.method + "\",\"settings\":" + run.settings
                  + ",\"repeat\":" + std::to_string(run.repeat) + ",\"seed\":\"1234\",\"budget\":{\"iterations\":30},"
                  + "\"seconds\":10,\"best_fitness\":" + std::to_string(run.best)
                  + ",\"true_evaluations\":" + std::to_string(evaluations)
                  + ",\"estimated_evaluations\":0,\"iterations\":1,\"wall_seconds\":" + std::to_string(run.wallSeconds)
                  + "}");
}

const char *const kProvenance =
    "\"provenance\":{\"tool\":\"loco\",\"version\":\"0.1.0\",\"spec_sha256\":\"ab12\",\"started\":\"2024-01-01T00:00:00Z\"}";

// r_min = 1 is the baseline; 0.9 is as good and faster; 0.8 is faster but worse.
void writeSweep(const QTemporaryDir &dir, bool partial = false)
{
    writeFile(dir.filePath("study.json"),
              std::string("{\"name\":\"rmin\",\"kind\":\"sweep\",\"base_seed\":7,\"repeats\":4,"
                          "\"robots\":[\"robots/snake3.grid\"],\"cpgs\":[\"sine\"],\"methods\":[\"fe-pso\"],"
                          "\"budget\":{\"iterations\":30},\"seconds\":10,"
                          "\"settings\":{\"r_min\":[1,0.9,0.8]},\"baseline\":{\"r_min\":1},")
                  + kProvenance + "}");
    const std::vector<std::pair<std::string, std::vector<double>>> rows{
        {"1", {1.0, 1.2, 1.1, 1.3}}, {"0.9", {1.05, 1.15, 1.25, 1.1}}, {"0.8", {0.5, 0.6, 0.55, 0.45}}};
    const std::vector<double> seconds{10, 8, 6};
    for (std::size_t r = 0; r < rows.size(); ++r) {
        for (int k = 0; k < 4; ++k) {
            if (partial && r == 2 && k == 3)
                continue;
            RunSpec run;
            run.id = "snake3-sine-fe-pso-r_min=" + rows[r].first + "-rep0" + std::to_string(k);
            run.method = "fe-pso";
            run.settings = "{\"r_min\":" + rows[r].first + ",\"vmax\":0.2,\"failures\":\"none\"}";
            run.repeat = k;
            run.best = rows[r].second[static_cast<std::size_t>(k)];
            run.wallSeconds = seconds[r] + 0.1 * k;
            writeRun(dir, run);
        }
    }
}

} // namespace

TEST(Study, BestSoFarIsTheLastRowWithinBudget)
{
    AnalysisRun run;
    run.history = {{1, 20, 0, 0.1, 0}, {2, 40, 0, 0.3, 0}, {3, 40, 5, 0.35, 0}, {4, 55, 9, 0.5, 0}};
    EXPECT_FALSE(run.bestSoFar(19).has_value());
    EXPECT_DOUBLE_EQ(*run.bestSoFar(20), 0.1);
    EXPECT_DOUBLE_EQ(*run.bestSoFar(40), 0.35); // the last of the rows at 40
    EXPECT_DOUBLE_EQ(*run.bestSoFar(54), 0.35);
    EXPECT_DOUBLE_EQ(*run.bestSoFar(1000), 0.5);
}

TEST(Sweep, WelchAgainstBaselineAndTheChosenRmin)
{
    QTemporaryDir dir;
    writeSweep(dir);
    const auto study = loadStudy(dir.path());
    ASSERT_TRUE(study) << whyNot(study);
    EXPECT_EQ(study->runs.size(), 12u);
    EXPECT_FALSE(study->isPartial());
    EXPECT_EQ(study->specSha256, "ab12");
    const AnalysisResults results = analyseStudy(*study);
    ASSERT_TRUE(results.sweep);
    const AnalysisSweep &sweep = *results.sweep;
    ASSERT_EQ(sweep.rows.size(), 3u);
    // Spec order: 1, 0.9, 0.8.
    EXPECT_EQ(sweep.rows[0].coordinates[0].second.text, "1");
    EXPECT_TRUE(sweep.rows[0].baseline);
    EXPECT_DOUBLE_EQ(sweep.rows[0].pValue, 1.0);
    EXPECT_NEAR(sweep.rows[0].meanBest, 1.15, 1e-12);
    // Reference: Welch by hand in Python, p by Simpson integration of the t density.
    EXPECT_NEAR(sweep.rows[1].t, -0.161514570617449, 1e-9);
    EXPECT_NEAR(sweep.rows[1].df, 5.20327868852459, 1e-9);
    EXPECT_NEAR(sweep.rows[1].pValue, 0.877773445970152, 1e-6);
    EXPECT_NEAR(sweep.rows[2].pValue, 0.000623348401283308, 1e-6);
    EXPECT_NEAR(sweep.rows[1].relativeTime, 8.15 / 10.15, 1e-12);
    EXPECT_NEAR(sweep.rows[2].relativeTime, 6.15 / 10.15, 1e-12);
    // Table 4.1 rule: 0.8 is fastest but p < 0.4, so 0.9.
    ASSERT_EQ(sweep.choices.size(), 1u);
    EXPECT_EQ(sweep.choices[0].setting, "r_min=0.9");
    EXPECT_FALSE(sweep.choices[0].fellBack);
    EXPECT_EQ(sweep.choices[0].robot, "snake3");

    ASSERT_TRUE(writeAnalysisTables(dir.path(), results));
    const std::string table = readFile(dir.filePath("tables/sweep.csv"));
    EXPECT_NE(table.find("snake3,sine,fe-pso,,0.9,4,"), std::string::npos) << table;
    const std::string choice = readFile(dir.filePath("tables/sweep_choice.csv"));
    EXPECT_NE(choice.find("snake3,sine,fe-pso,,r_min=0.9,"), std::string::npos) << choice;
}

TEST(Sweep, NoSettingQualifiesKeepsTheBaseline)
{
    QTemporaryDir dir;
    writeSweep(dir);
    // A stricter rule than any row's p-value.
    auto study = loadStudy(dir.path());
    ASSERT_TRUE(study);
    study->options.pMin = 0.95;
    const AnalysisSweep sweep = *analyseStudy(*study).sweep;
    ASSERT_EQ(sweep.choices.size(), 1u);
    EXPECT_TRUE(sweep.choices[0].fellBack);
    EXPECT_EQ(sweep.choices[0].setting, "r_min=1");
}

TEST(Sweep, PartialStudyCountsFinishedRuns)
{
    QTemporaryDir dir;
    writeSweep(dir, true);
    QDir().mkpath(dir.filePath("runs/snake3-sine-fe-pso-r_min=0.8-rep03")); // started, no run.json yet
    const auto study = loadStudy(dir.path());
    ASSERT_TRUE(study) << whyNot(study);
    EXPECT_EQ(study->runs.size(), 11u);
    EXPECT_EQ(study->expectedRuns(), 12);
    EXPECT_EQ(study->unfinishedRuns, 1);
    EXPECT_TRUE(study->isPartial());
}

TEST(Comparison, BoxesMedianCurveAndTargets)
{
    QTemporaryDir dir;
    writeFile(dir.filePath("study.json"),
              std::string("{\"name\":\"cmp\",\"kind\":\"comparison\",\"base_seed\":1,\"repeats\":3,"
                          "\"robots\":[\"robots/snake5.grid\"],\"cpgs\":[\"sine\"],\"methods\":[\"pso\",\"fe-pso\"],"
                          "\"budget\":{\"iterations\":4},\"seconds\":10,\"targets\":[0.5],"
                          "\"report\":{\"bins\":4},")
                  + kProvenance + "}");
    // pso: 100 evaluations per iteration, 4 iterations; fe-pso: 50 per iteration, ends at 200.
    const std::vector<std::vector<double>> pso{{0.1, 0.2, 0.3, 0.4}, {0.2, 0.4, 0.6, 0.8}, {0.3, 0.5, 0.7, 0.9}};
    const std::vector<std::vector<double>> fe{{0.2, 0.3, 0.5, 0.6}, {0.1, 0.4, 0.45, 0.5}, {0.3, 0.6, 0.7, 0.7}};
    for (int k = 0; k < 3; ++k) {
        RunSpec a;
        a.id = "snake5-sine-pso-rep0" + std::to_string(k);
        a.robot = "robots/snake5.grid";
        a.method = "pso";
        a.repeat = k;
        a.best = pso[k].back();
        a.historyCsv = history({100, 200, 300, 400}, pso[k]);
        writeRun(dir, a);
        RunSpec b = a;
        b.id = "snake5-sine-fe-pso-rep0" + std::to_string(k);
        b.method = "fe-pso";
        b.best = fe[k].back();
        b.historyCsv = history({50, 100, 150, 200}, fe[k]);
        writeRun(dir, b);
    }
    const auto study = loadStudy(dir.path());
    ASSERT_TRUE(study) << whyNot(study);
    const AnalysisResults results = analyseStudy(*study);
    ASSERT_TRUE(results.comparison);
    ASSERT_EQ(results.comparison->groups.size(), 1u);
    const ComparisonGroup &g = results.comparison->groups[0];
    EXPECT_EQ(g.methods, (std::vector<std::string>{"pso", "fe-pso"}));
    EXPECT_EQ(g.maxEvaluations, 400);
    EXPECT_EQ(g.bins, (std::vector<long long>{100, 200, 300, 400}));
    ASSERT_EQ(g.boxes.size(), 8u);
    // Bin 200: pso at its 2nd row {0.2, 0.4, 0.5}; fe-pso at its 4th {0.6, 0.5, 0.7}.
    EXPECT_EQ(g.boxes[2].method, "pso");
    EXPECT_DOUBLE_EQ(g.boxes[2].box.median, 0.4);
    EXPECT_DOUBLE_EQ(g.boxes[2].box.lowerQuartile, 0.3);
    EXPECT_FALSE(g.boxes[2].finished);
    EXPECT_DOUBLE_EQ(g.boxes[3].box.median, 0.6);
    EXPECT_FALSE(g.boxes[3].finished);
    // Bin 300: fe-pso ended at 200, its box shows the final results.
    EXPECT_TRUE(g.boxes[5].finished);
    EXPECT_DOUBLE_EQ(g.boxes[5].box.median, 0.6);
    // Median curve at 150: pso {0.1, 0.2, 0.3} -> 0.2; fe-pso {0.5, 0.45, 0.7} -> 0.5.
    bool seenPso = false;
    bool seenFe = false;
    for (const ComparisonPoint &p : g.curve) {
        if (p.evaluations == 150 && p.method == "pso") {
            EXPECT_DOUBLE_EQ(p.median, 0.2);
            seenPso = true;
        }
        if (p.evaluations == 150 && p.method == "fe-pso") {
            EXPECT_DOUBLE_EQ(p.median, 0.5);
            seenFe = true;
        }
        EXPECT_FALSE(p.method == "pso" && p.evaluations < 100) << "no pso result before 100 evaluations";
    }
    EXPECT_TRUE(seenPso && seenFe);
    // Median >= 0.5: pso's medians are 0.2, 0.4, 0.6 at 100, 200, 300; fe-pso's 0.2, 0.4, 0.5 at 50, 100, 150.
    // Then each method's final median: pso's 0.8 (pso at 400, fe-pso never),
    // fe-pso's 0.6 (pso at 300, fe-pso at 200): "pso needs 300 to match fe-pso".
    ASSERT_EQ(g.targets.size(), 6u);
    EXPECT_EQ(g.targets[0].method, "pso");
    EXPECT_EQ(g.targets[0].evaluations.value_or(-1), 300);
    EXPECT_EQ(g.targets[1].evaluations.value_or(-1), 150);
    EXPECT_EQ(g.targets[2].source, "final median of pso");
    EXPECT_DOUBLE_EQ(g.targets[2].target, 0.8);
    EXPECT_EQ(g.targets[2].evaluations.value_or(-1), 400);
    EXPECT_FALSE(g.targets[3].evaluations);
    EXPECT_EQ(g.targets[4].source, "final median of fe-pso");
    EXPECT_DOUBLE_EQ(g.targets[4].target, 0.6);
    EXPECT_EQ(g.targets[4].evaluations.value_or(-1), 300);
    EXPECT_EQ(g.targets[5].evaluations.value_or(-1), 200);

    ASSERT_TRUE(writeAnalysisTables(dir.path(), results));
    const std::string boxes = readFile(dir.filePath("tables/comparison_boxes.csv"));
    EXPECT_NE(boxes.find("snake5 sine,pso,200,3,0.2,0.2,0.3,0.4,0.45,0.5,0.5,0"), std::string::npos) << boxes;
    const std::string targets = readFile(dir.filePath("tables/comparison_targets.csv"));
    EXPECT_NE(targets.find("snake5 sine,fe-pso,0.5,spec,150"), std::string::npos) << targets;
}

TEST(Failures, MeanPerScenarioAndWorstPerColumn)
{
    QTemporaryDir dir;
    writeFile(dir.filePath("study.json"),
              std::string("{\"name\":\"fail\",\"kind\":\"failures\",\"base_seed\":1,\"repeats\":2,"
                          "\"robots\":[\"robots/snake3.grid\"],\"cpgs\":[\"sine\"],\"methods\":[\"pso\"],"
                          "\"budget\":{\"iterations\":2},\"seconds\":10,\"max_failed\":1,"
                          "\"settings\":{\"failures\":[\"none\",\"all:1\"]},")
                  + kProvenance + "}");
    const std::vector<std::string> modes{"none", "all:1"};
    // Rows sorted by fitness (healthy first), as `loco failures` prints them: order differs per run;
    // scenario labels may be numbers or the runner's text ("none", "stuck 1").
    const std::vector<std::vector<std::string>> csv{
        {"0,0,,1.0\n1,1,2,0.4\n2,1,0,0.3\n3,1,1,0.2\n", "0,0,,0.8\n1,1,0,0.5\n2,1,2,0.3\n3,1,1,0.1\n"},
        {"none,0,,0.9\nstuck 1,1,1,0.8\nstuck 0,1,0,0.7\nstuck 2,1,2,0.6\n", "0,0,,0.9\n1,1,\"2\",0.65\n2,1,0,0.7\n3,1,1,0.6\n"}};
    for (int m = 0; m < 2; ++m) {
        for (int k = 0; k < 2; ++k) {
            RunSpec run;
            run.id = "snake3-sine-pso-failures=" + modes[m] + "-rep0" + std::to_string(k);
            run.settings = "{\"failures\":\"" + modes[m] + "\"}";
            run.repeat = k;
            run.best = 1;
            run.failuresCsv = "scenario,failed_count,failed_modules,fitness\n" + csv[m][k];
            writeRun(dir, run);
        }
    }
    const auto study = loadStudy(dir.path());
    ASSERT_TRUE(study) << whyNot(study);
    const AnalysisResults results = analyseStudy(*study);
    ASSERT_TRUE(results.failures);
    const AnalysisFailures &f = *results.failures;
    ASSERT_EQ(f.columns.size(), 2u);
    EXPECT_EQ(f.columns[0].training, "none");
    EXPECT_EQ(f.columns[1].training, "all:1");
    ASSERT_EQ(f.columns[0].points.size(), 4u);
    EXPECT_EQ(f.columns[0].points[0].failedCount, 0);
    EXPECT_NEAR(f.columns[0].points[0].mean, 0.9, 1e-12);
    // Module 1 failed: (0.2 + 0.1) / 2 is the worst of column "none".
    const FailurePoint &worst = f.columns[0].points[static_cast<std::size_t>(f.columns[0].worst)];
    EXPECT_EQ(worst.modules, "1");
    EXPECT_NEAR(worst.mean, 0.15, 1e-12);
    const FailurePoint &worst1 = f.columns[1].points[static_cast<std::size_t>(f.columns[1].worst)];
    EXPECT_EQ(worst1.modules, "2");
    EXPECT_NEAR(worst1.mean, 0.625, 1e-12);

    ASSERT_TRUE(writeAnalysisTables(dir.path(), results));
    const std::string table = readFile(dir.filePath("tables/failures_worst.csv"));
    EXPECT_NE(table.find("snake3,sine,none,,2,0.9,1,1,0.15,0.15"), std::string::npos) << table;
    EXPECT_NE(table.find("snake3,sine,all:1,,2,0.9,1,2,0.625,0.625"), std::string::npos) << table;
}

TEST(Errors, MalformedFilesAreNamedWithLine)
{
    QTemporaryDir dir;
    writeSweep(dir);
    const QString history = dir.filePath("runs/snake3-sine-fe-pso-r_min=0.9-rep01/history.csv");
    writeFile(history, "iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds\n"
                       "1,20,0,0.5,0,0,1,0\n2,4x0,0,0.6,0,0,2,0\n");
    Error error = errorOf(loadStudy(dir.path()));
    EXPECT_NE(error.file.find("rep01/history.csv"), std::string::npos) << error.toString();
    EXPECT_EQ(error.line, 3);
    EXPECT_EQ(error.column, 3);
    EXPECT_NE(error.message.find("true_evaluations"), std::string::npos);

    writeFile(history, "iteration,best\n1,0.5\n");
    error = errorOf(loadStudy(dir.path()));
    EXPECT_EQ(error.line, 1);
    EXPECT_NE(error.message.find("true_evaluations"), std::string::npos) << error.toString();

    QFile::remove(history);
    error = errorOf(loadStudy(dir.path()));
    EXPECT_NE(error.toString().find("history.csv: cannot open"), std::string::npos) << error.toString();
    writeFile(history, ::history({20}, {1.0}));

    writeFile(dir.filePath("runs/snake3-sine-fe-pso-r_min=1-rep00/run.json"), "{\"id\": \"x\",\n \"robot\": }");
    error = errorOf(loadStudy(dir.path()));
    EXPECT_NE(error.file.find("rep00/run.json"), std::string::npos) << error.toString();
    EXPECT_EQ(error.line, 2);

    writeFile(dir.filePath("runs/snake3-sine-fe-pso-r_min=1-rep00/run.json"), "{\"id\": \"x\"}");
    error = errorOf(loadStudy(dir.path()));
    EXPECT_NE(error.message.find("missing \"robot\""), std::string::npos) << error.toString();

    QTemporaryDir empty;
    error = errorOf(loadStudy(empty.path()));
    EXPECT_NE(error.toString().find("study.json: cannot open"), std::string::npos) << error.toString();
    writeFile(empty.filePath("study.json"), "{\"kind\":\"bogus\"}");
    error = errorOf(loadStudy(empty.path()));
    EXPECT_NE(error.message.find("\"kind\""), std::string::npos);
}

TEST(Errors, FailureStudyNeedsFailuresCsv)
{
    QTemporaryDir dir;
    writeFile(dir.filePath("study.json"), "{\"kind\":\"failures\",\"max_failed\":1}");
    RunSpec run;
    run.id = "r";
    run.best = 1;
    writeRun(dir, run);
    const Error error = errorOf(loadStudy(dir.path()));
    EXPECT_NE(error.toString().find("failures.csv: cannot open"), std::string::npos) << error.toString();
}

TEST(Failures, ModuleSetsAreCanonical)
{
    QTemporaryDir dir;
    writeFile(dir.filePath("study.json"), "{\"kind\":\"failures\",\"max_failed\":2,\"settings\":{\"failures\":[\"all:2\"]}}");
    // The runner writes "2;0"; another tool might write "0 2" or quote "0,2": one scenario.
    const std::vector<std::string> rows{"none,0,,1\nstuck 2;0,2,2;0,0.2\n", "none,0,,1\nx,2,0 2,0.4\n",
                                        "none,0,,1\nx,2,\"0,2\",0.6\n"};
    for (int k = 0; k < 3; ++k) {
        RunSpec run;
        run.id = "r" + std::to_string(k);
        run.best = 1;
        run.settings = "{\"failures\":\"all:2\"}";
        run.failuresCsv = "scenario,failed_count,failed_modules,fitness\n" + rows[static_cast<std::size_t>(k)];
        writeRun(dir, run);
    }
    const auto study = loadStudy(dir.path());
    ASSERT_TRUE(study) << whyNot(study);
    const AnalysisFailures f = *analyseStudy(*study).failures;
    ASSERT_EQ(f.columns.size(), 1u);
    ASSERT_EQ(f.columns[0].points.size(), 2u);
    EXPECT_EQ(f.columns[0].points[1].modules, "0 2");
    EXPECT_EQ(f.columns[0].points[1].n, 3);
    EXPECT_NEAR(f.columns[0].points[1].mean, 0.4, 1e-12);
}
