// SPDX-License-Identifier: GPL-3.0-or-later
#include "experiment/analysisstudy.h"
#include "textposition.h"

#include "boundedfile.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

namespace loco {

namespace {

std::string shortest(double x)
{
    if (x == 0)
        return "0"; // also folds -0
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
    return std::string(buffer.data(), result.ptr);
}

Error fileError(const QString &path, const std::string &message, int line = 0, int column = 0)
{
    return Error{QDir::toNativeSeparators(path).toStdString(), line, column, message};
}

Result<QJsonObject> readJsonObject(const QString &path)
{
    const Result<QByteArray> bytes = readBoundedFile(QDir::toNativeSeparators(path), files::kStudyFile);
    if (!bytes)
        return bytes.error();
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumnAt(*bytes, parseError.offset);
        return fileError(path, "malformed JSON: " + parseError.errorString().toStdString(), line, column);
    }
    if (!doc.isObject())
        return fileError(path, "expected a JSON object");
    return doc.object();
}

std::vector<std::string> stringList(const QJsonValue &value)
{
    std::vector<std::string> list;
    if (value.isString())
        list.push_back(value.toString().toStdString());
    for (const QJsonValue &item : value.toArray())
        list.push_back(item.isString() ? item.toString().toStdString() : sweptValueFromJson(item).text);
    return list;
}

std::string robotBaseName(const std::string &robot)
{
    return QFileInfo(QString::fromStdString(robot)).completeBaseName().toStdString();
}

bool parseDouble(const std::string &text, double &value)
{
    const char *begin = text.data();
    const char *end = text.data() + text.size();
    while (begin < end && *begin == ' ')
        ++begin;
    while (end > begin && (end[-1] == ' ' || end[-1] == '\r'))
        --end;
    if (begin < end && *begin == '+')
        ++begin;
    const auto result = std::from_chars(begin, end, value);
    return result.ec == std::errc() && result.ptr == end && begin != end;
}

bool parseInteger(const std::string &text, long long &value)
{
    double d = 0;
    if (!parseDouble(text, d) || !std::isfinite(d) || d != std::floor(d) || std::fabs(d) > 9.0e15)
        return false;
    value = static_cast<long long>(d);
    return true;
}

// A CSV file as header -> column index plus records with their line numbers.
struct CsvTable
{
    std::map<std::string, std::size_t> columns;
    std::vector<std::pair<int, std::vector<std::string>>> records;
    std::vector<std::vector<int>> starts; // 1-based column of each field
};

Result<CsvTable> readCsv(const QString &path, const std::vector<std::string> &required)
{
    const Result<QByteArray> bytes = readBoundedFile(QDir::toNativeSeparators(path), files::kStudyFile);
    if (!bytes)
        return bytes.error();
    const std::string text = bytes->toStdString();
    std::istringstream in(text);
    std::string line;
    CsvTable table;
    int lineNumber = 0;
    bool haveHeader = false;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty())
            continue;
        std::vector<int> starts;
        std::vector<std::string> fields = splitCsvLine(line, &starts);
        if (!haveHeader) {
            for (std::size_t i = 0; i < fields.size(); ++i)
                table.columns[fields[i]] = i;
            for (const std::string &name : required) {
                if (!table.columns.count(name))
                    return fileError(path, "the header has no column '" + name + "'", lineNumber, 1);
            }
            haveHeader = true;
            continue;
        }
        if (fields.size() < table.columns.size())
            return fileError(path,
                             "expected " + std::to_string(table.columns.size()) + " fields, found "
                                 + std::to_string(fields.size()),
                             lineNumber, static_cast<int>(line.size()) + 1);
        table.records.emplace_back(lineNumber, std::move(fields));
        table.starts.push_back(std::move(starts));
    }
    if (!haveHeader)
        return fileError(path, "empty file: expected a header line");
    return table;
}

// Reads one numeric field of a CSV record into `value`, naming line and column on failure.
template<typename T>
Result<void> csvNumber(const QString &path, const CsvTable &table, std::size_t record, const std::string &column,
                       T &value)
{
    const std::size_t index = table.columns.at(column);
    const std::string &field = table.records[record].second[index];
    bool ok = false;
    if constexpr (std::is_floating_point_v<T>) {
        ok = parseDouble(field, value);
    } else {
        long long integer = 0;
        ok = parseInteger(field, integer);
        value = static_cast<T>(integer);
    }
    if (!ok)
        return fileError(path, "'" + column + "': not a number: '" + field + "'", table.records[record].first,
                         table.starts[record][index]);
    return success();
}

std::string canonicalModules(const std::string &text)
{
    std::vector<std::string> tokens;
    std::string token;
    for (char c : text + " ") {
        if (c == ' ' || c == ',' || c == ';' || c == '+' || c == '|' || c == '\t') {
            if (!token.empty() && token != "none" && token != "healthy")
                tokens.push_back(token);
            token.clear();
        } else {
            token += c;
        }
    }
    const bool numeric = std::all_of(tokens.begin(), tokens.end(), [](const std::string &t) {
        return std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
    });
    std::sort(tokens.begin(), tokens.end(), [numeric](const std::string &a, const std::string &b) {
        if (numeric && a.size() != b.size())
            return a.size() < b.size();
        return a < b;
    });
    std::string joined;
    for (const std::string &t : tokens)
        joined += (joined.empty() ? "" : " ") + t;
    return joined;
}

Result<std::vector<HistoryRow>> readHistory(const QString &path)
{
    const auto table = readCsv(path, {"true_evaluations", "best"});
    if (!table)
        return table.error();
    std::vector<HistoryRow> rows;
    const bool hasIteration = table->columns.count("iteration") > 0;
    const bool hasEstimated = table->columns.count("estimated_evaluations") > 0;
    const bool hasElapsed = table->columns.count("elapsed_seconds") > 0;
    for (std::size_t i = 0; i < table->records.size(); ++i) {
        HistoryRow row;
        Result<void> read = success();
        if (read && hasIteration)
            read = csvNumber(path, *table, i, "iteration", row.iteration);
        if (read)
            read = csvNumber(path, *table, i, "true_evaluations", row.trueEvaluations);
        if (read && hasEstimated)
            read = csvNumber(path, *table, i, "estimated_evaluations", row.estimatedEvaluations);
        if (read)
            read = csvNumber(path, *table, i, "best", row.best);
        if (read && hasElapsed)
            read = csvNumber(path, *table, i, "elapsed_seconds", row.elapsedSeconds);
        if (!read)
            return read.error();
        if (!rows.empty() && row.trueEvaluations < rows.back().trueEvaluations) {
            const std::size_t column = table->columns.at("true_evaluations");
            return fileError(path, "true_evaluations decreases", table->records[i].first, table->starts[i][column]);
        }
        rows.push_back(row);
    }
    return rows;
}

Result<std::vector<FailureRow>> readFailures(const QString &path)
{
    const auto table = readCsv(path, {"scenario", "failed_count", "failed_modules", "fitness"});
    if (!table)
        return table.error();
    std::vector<FailureRow> rows;
    for (std::size_t i = 0; i < table->records.size(); ++i) {
        FailureRow row;
        row.scenario = table->records[i].second[table->columns.at("scenario")];
        Result<void> read = csvNumber(path, *table, i, "failed_count", row.failedCount);
        if (read)
            read = csvNumber(path, *table, i, "fitness", row.fitness);
        if (!read)
            return read.error();
        row.failedModules = canonicalModules(table->records[i].second[table->columns.at("failed_modules")]);
        rows.push_back(row);
    }
    return rows;
}

Result<void> requireKeys(const QJsonObject &object, const QString &path, std::initializer_list<const char *> keys)
{
    for (const char *key : keys) {
        if (!object.contains(QLatin1String(key)))
            return fileError(path, std::string("missing \"") + key + "\"");
    }
    return success();
}

Result<AnalysisRun> readRun(const QString &folder, bool failureStudy)
{
    const QString path = folder + QStringLiteral("/run.json");
    const auto json = readJsonObject(path);
    if (!json)
        return json.error();
    if (auto present = requireKeys(*json, path, {"robot", "cpg", "method", "best_fitness"}); !present)
        return present.error();
    if (!(*json)[QLatin1String("best_fitness")].isDouble())
        return fileError(path, "\"best_fitness\" must be a number");
    AnalysisRun run;
    run.id = json->value(QLatin1String("id")).toString(QFileInfo(folder).fileName()).toStdString();
    run.group = json->value(QLatin1String("group")).toString().toStdString();
    run.robot = json->value(QLatin1String("robot")).toString().toStdString();
    run.robotName = robotBaseName(run.robot);
    run.cpg = json->value(QLatin1String("cpg")).toString().toStdString();
    run.method = json->value(QLatin1String("method")).toString().toStdString();
    const QJsonObject settings = json->value(QLatin1String("settings")).toObject();
    for (auto it = settings.begin(); it != settings.end(); ++it)
        run.settings[it.key().toStdString()] = sweptValueFromJson(it.value());
    run.repeat = json->value(QLatin1String("repeat")).toInt();
    const QJsonValue seed = json->value(QLatin1String("seed"));
    // Integers parse exactly (Qt keeps them as 64-bit); print them in full, not as 1.2e+18.
    run.seed = seed.isString()   ? seed.toString().toStdString()
               : seed.isDouble() ? (seed.toDouble() == std::floor(seed.toDouble()) ? std::to_string(seed.toInteger())
                                                                                   : shortest(seed.toDouble()))
                                 : "";
    run.bestFitness = json->value(QLatin1String("best_fitness")).toDouble();
    run.trueEvaluations = json->value(QLatin1String("true_evaluations")).toInteger();
    run.estimatedEvaluations = json->value(QLatin1String("estimated_evaluations")).toInteger();
    run.iterations = json->value(QLatin1String("iterations")).toInt();
    run.wallSeconds = json->value(QLatin1String("wall_seconds")).toDouble(std::nan(""));

    const auto history = readHistory(folder + QStringLiteral("/history.csv"));
    if (!history)
        return history.error();
    run.history = *history;
    if (failureStudy) {
        const auto failures = readFailures(folder + QStringLiteral("/failures.csv"));
        if (!failures)
            return failures.error();
        run.failures = *failures;
    }
    return run;
}

} // namespace

bool SweptValue::operator==(const SweptValue &other) const
{
    if (number && other.number)
        return std::fabs(*number - *other.number) <= 1e-12 * std::max(1.0, std::fabs(*number));
    return text == other.text;
}

std::optional<double> AnalysisRun::bestSoFar(long long evaluations) const
{
    // Rows are ascending in true_evaluations: the last one within budget.
    const auto it = std::upper_bound(history.begin(), history.end(), evaluations,
                                     [](long long e, const HistoryRow &row) { return e < row.trueEvaluations; });
    if (it == history.begin())
        return std::nullopt;
    return std::prev(it)->best;
}

SweptValue AnalysisRun::setting(const std::string &name) const
{
    const auto it = settings.find(name);
    return it == settings.end() ? SweptValue{} : it->second;
}

long long AnalysisStudy::expectedRuns() const
{
    long long count = std::max<long long>(1, repeats);
    count *= std::max<std::size_t>(1, robots.size());
    count *= std::max<std::size_t>(1, cpgs.size());
    count *= std::max<std::size_t>(1, methods.size());
    for (const auto &[name, values] : settings)
        count *= std::max<std::size_t>(1, values.size());
    return count;
}

int AnalysisStudy::settingOrder(const std::string &name, const SweptValue &value) const
{
    for (const auto &[key, values] : settings) {
        if (key != name)
            continue;
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (values[i] == value)
                return static_cast<int>(i);
        }
    }
    return -1;
}

bool AnalysisStudy::isSwept(const std::string &name) const
{
    return std::any_of(settings.begin(), settings.end(), [&](const auto &entry) { return entry.first == name; });
}

SweptValue sweptValueFromJson(const QJsonValue &value)
{
    SweptValue result;
    if (value.isDouble()) {
        result.number = value.toDouble();
        result.text = shortest(*result.number);
    } else if (value.isString()) {
        result.text = value.toString().toStdString();
    } else if (value.isBool()) {
        result.text = value.toBool() ? "true" : "false";
    } else if (!value.isNull() && !value.isUndefined()) {
        const QJsonDocument doc = value.isArray() ? QJsonDocument(value.toArray()) : QJsonDocument(value.toObject());
        result.text = doc.toJson(QJsonDocument::Compact).toStdString();
    }
    return result;
}

std::vector<std::string> splitCsvLine(const std::string &line, std::vector<int> *columns)
{
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    int column = 1;
    int start = 1;
    for (std::size_t i = 0; i < line.size(); ++i, ++column) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
                ++column;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.push_back(field);
            if (columns)
                columns->push_back(start);
            field.clear();
            start = column + 1;
        } else {
            field += c;
        }
    }
    fields.push_back(field);
    if (columns)
        columns->push_back(start);
    return fields;
}

Result<AnalysisStudy> loadStudy(const QString &dir)
{
    AnalysisStudy study;
    study.dir = dir;
    const QString specPath = QDir(dir).filePath(QStringLiteral("study.json"));
    const auto spec = readJsonObject(specPath);
    if (!spec)
        return spec.error();
    study.spec = *spec;
    study.kind = spec->value(QLatin1String("kind")).toString().toStdString();
    if (study.kind != "sweep" && study.kind != "comparison" && study.kind != "failures")
        return fileError(specPath, "\"kind\" must be \"sweep\", \"comparison\" or \"failures\"");
    study.name = spec->value(QLatin1String("name")).toString(QFileInfo(dir).fileName()).toStdString();
    const QJsonValue baseSeed = spec->value(QLatin1String("base_seed"));
    study.baseSeed = baseSeed.isString() ? baseSeed.toString().toULongLong()
                                         : static_cast<std::uint64_t>(std::max(0.0, baseSeed.toDouble()));
    study.repeats = spec->value(QLatin1String("repeats")).toInt(1);
    study.robots = stringList(spec->value(QLatin1String("robots")));
    study.cpgs = stringList(spec->value(QLatin1String("cpgs")));
    study.methods = stringList(spec->value(QLatin1String("methods")));
    const QJsonObject settings = spec->value(QLatin1String("settings")).toObject();
    for (auto it = settings.begin(); it != settings.end(); ++it) {
        std::vector<SweptValue> values;
        if (it.value().isArray()) {
            for (const QJsonValue &v : it.value().toArray())
                values.push_back(sweptValueFromJson(v));
        } else {
            values.push_back(sweptValueFromJson(it.value()));
        }
        study.settings.emplace_back(it.key().toStdString(), std::move(values));
    }
    const QJsonObject baseline = spec->value(QLatin1String("baseline")).toObject();
    for (auto it = baseline.begin(); it != baseline.end(); ++it)
        study.baseline[it.key().toStdString()] = sweptValueFromJson(it.value());
    study.maxFailed = spec->value(QLatin1String("max_failed")).toInt();
    for (const QJsonValue &v : spec->value(QLatin1String("targets")).toArray()) {
        if (!v.isDouble())
            return fileError(specPath, "\"targets\" must be numbers");
        study.targets.push_back(v.toDouble());
    }
    const QJsonObject report = spec->value(QLatin1String("report")).toObject();
    study.options.bins = std::max(1, report.value(QLatin1String("bins")).toInt(study.options.bins));
    study.options.curvePoints = std::max(2, report.value(QLatin1String("curve_points")).toInt(study.options.curvePoints));
    study.options.pMin = report.value(QLatin1String("p_min")).toDouble(study.options.pMin);
    const QJsonObject provenance = spec->value(QLatin1String("provenance")).toObject();
    study.tool = provenance.value(QLatin1String("tool")).toString().toStdString();
    study.version = provenance.value(QLatin1String("version")).toString().toStdString();
    study.specSha256 = provenance.value(QLatin1String("spec_sha256")).toString().toStdString();
    study.started = provenance.value(QLatin1String("started")).toString().toStdString();
    study.fitnessUnit = provenance.value(QLatin1String("fitness_unit")).toString(QStringLiteral("metres")).toStdString();

    const QDir runsDir(QDir(dir).filePath(QStringLiteral("runs")));
    const QStringList folders = runsDir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
    for (const QString &name : folders) {
        const QString folder = runsDir.filePath(name);
        if (!QFileInfo::exists(folder + QStringLiteral("/run.json"))) {
            ++study.unfinishedRuns; // still running, or interrupted before its end
            continue;
        }
        auto run = readRun(folder, study.kind == "failures");
        if (!run)
            return run.error();
        study.runs.push_back(std::move(*run));
    }
    std::sort(study.runs.begin(), study.runs.end(),
              [](const AnalysisRun &a, const AnalysisRun &b) { return a.id < b.id; });
    return study;
}

} // namespace loco
