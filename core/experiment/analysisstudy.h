// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A study directory (see docs/experiments.md) read into plain values for the
// report's analyses: the spec, its provenance and every finished run.

#include "result.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// One swept-setting value: its canonical text (numbers in shortest
// round-trip form, "0.8") and the number when it is one.
struct SweptValue
{
    std::string text;
    std::optional<double> number;

    bool operator==(const SweptValue &other) const;
};

// One row of a run's history.csv.
struct HistoryRow
{
    int iteration = 0;
    long long trueEvaluations = 0;
    long long estimatedEvaluations = 0;
    double best = 0;
    double elapsedSeconds = 0;
};

// One row of a run's failures.csv: the best gait under one failure scenario.
struct FailureRow
{
    std::string scenario; // the runner's label ("none", "stuck 2;3", ...): informative only
    int failedCount = 0;
    std::string failedModules; // canonical: module ids ascending, space separated; "" when healthy
    double fitness = 0;
};

// One finished run (its run.json was written).
struct AnalysisRun
{
    std::string id;
    std::string group;
    std::string robot;     // as in run.json
    std::string robotName; // file base name: "snake5"
    std::string cpg;
    std::string method;
    std::map<std::string, SweptValue> settings;
    int repeat = 0;
    std::string seed; // as printed in run.json (64-bit seeds may be strings)
    double bestFitness = 0;
    long long trueEvaluations = 0;
    long long estimatedEvaluations = 0;
    int iterations = 0;
    double wallSeconds = 0;
    std::vector<HistoryRow> history; // in file order (iterations ascending)
    std::vector<FailureRow> failures;

    // The best fitness found within `evaluations` true evaluations: the best
    // of the last history row with true_evaluations <= evaluations; nullopt
    // when even the first row needed more.
    std::optional<double> bestSoFar(long long evaluations) const;
    // A setting's value, or an empty value when the run does not name it.
    SweptValue setting(const std::string &name) const;
};

// Settings of the report itself, from the spec's optional "report" object
// and the command line.
struct AnalysisOptions
{
    int bins = 20;       // box-plot bins over [0, most true evaluations]
    int curvePoints = 200; // points of a median curve
    double pMin = 0.4;   // Table 4.1 rule: lowest p-value still accepted
};

// A study directory read whole.
struct AnalysisStudy
{
    QString dir;
    QJsonObject spec; // study.json as written, provenance included
    std::string name;
    std::string kind; // sweep | comparison | failures
    std::uint64_t baseSeed = 0;
    int repeats = 1;
    std::vector<std::string> robots;
    std::vector<std::string> cpgs;
    std::vector<std::string> methods;
    std::vector<std::pair<std::string, std::vector<SweptValue>>> settings; // swept grid, spec order
    std::map<std::string, SweptValue> baseline;
    int maxFailed = 0;
    std::vector<double> targets;
    AnalysisOptions options;
    // provenance
    std::string tool;
    std::string version;
    std::string specSha256;
    std::string started;
    // What fitness counts distance in: studies before format 2 of the
    // results record no unit and counted metres.
    std::string fitnessUnit = "metres";

    std::vector<AnalysisRun> runs; // sorted by id
    int unfinishedRuns = 0;        // run folders without run.json

    // Runs the spec asks for: robots x cpgs x methods x settings grid x repeats.
    long long expectedRuns() const;
    bool isPartial() const { return static_cast<long long>(runs.size()) < expectedRuns(); }
    // Position of a value in the spec's list of that setting (for ordering); -1 when absent.
    int settingOrder(const std::string &name, const SweptValue &value) const;
    bool isSwept(const std::string &name) const;
};

// Canonical text of a JSON setting value (shortest round-trip numbers).
SweptValue sweptValueFromJson(const QJsonValue &value);

// Reads study.json, runs/*/run.json and each finished run's history.csv
// (and failures.csv for a failure study). Errors name the file, and for a
// CSV the line and column, of the first problem.
Result<AnalysisStudy> loadStudy(const QString &dir);

// Parses one CSV record (RFC 4180 quotes allowed); used for history.csv and failures.csv.
std::vector<std::string> splitCsvLine(const std::string &line, std::vector<int> *columns = nullptr);

} // namespace loco
