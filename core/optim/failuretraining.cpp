// SPDX-License-Identifier: GPL-3.0-or-later
#include "failuretraining.h"

#include "boundedfile.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <charconv>
#include <limits>

namespace loco {

namespace {

bool parseInt(std::string_view s, int &out)
{
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view s, char sep)
{
    std::vector<std::string_view> parts;
    for (std::size_t pos = 0;;) {
        const std::size_t next = s.find(sep, pos);
        parts.push_back(s.substr(pos, next == std::string_view::npos ? std::string_view::npos : next - pos));
        if (next == std::string_view::npos)
            return parts;
        pos = next + 1;
    }
}

void addCombinations(int moduleCount, int left, int from, FailureScenario &current, std::vector<FailureScenario> &out)
{
    if (left == 0) {
        out.push_back(current);
        return;
    }
    for (int id = from; id <= moduleCount; ++id) {
        current.set(id, {ModuleHealth::Stuck, 0.0});
        addCombinations(moduleCount, left - 1, id + 1, current, out);
        current.set(id, {});
    }
}

} // namespace

std::string_view aggregateName(FailureTraining::Aggregate a)
{
    switch (a) {
    case FailureTraining::Aggregate::Sum: return "sum";
    case FailureTraining::Aggregate::Mean: return "mean";
    case FailureTraining::Aggregate::Min: return "min";
    }
    return "sum";
}

std::optional<FailureTraining::Aggregate> aggregateFromName(std::string_view name)
{
    if (name == "sum") return FailureTraining::Aggregate::Sum;
    if (name == "mean") return FailureTraining::Aggregate::Mean;
    if (name == "min") return FailureTraining::Aggregate::Min;
    return std::nullopt;
}

std::vector<FailureScenario> stuckCombinations(int moduleCount, int maxFailed)
{
    std::vector<FailureScenario> all;
    for (int k = 0; k <= std::min(maxFailed, moduleCount); ++k) {
        FailureScenario current;
        addCombinations(moduleCount, k, 1, current, all);
    }
    return all;
}

double aggregateFitness(FailureTraining::Aggregate a, const std::vector<double> &values)
{
    if (values.empty())
        return 0.0;
    double sum = 0, lowest = std::numeric_limits<double>::infinity();
    for (double v : values) {
        sum += v;
        lowest = std::min(lowest, v);
    }
    switch (a) {
    case FailureTraining::Aggregate::Sum: return sum;
    case FailureTraining::Aggregate::Mean: return sum / double(values.size());
    case FailureTraining::Aggregate::Min: return lowest;
    }
    return sum;
}

Result<FailureTraining> FailureTraining::parse(std::string_view text, int moduleCount)
{
    FailureTraining t;
    auto fail = [&](std::string message) { return Error{"--failures", 0, 0, std::move(message)}; };
    if (text == "none")
        return t;
    if (text.starts_with("scenarios:")) {
        t.mode = Mode::Scenarios;
        t.scenarioFile = std::string(text.substr(10));
        const auto inFile = [&](std::string message) { return Error{t.scenarioFile, 0, 0, std::move(message)}; };
        const Result<QByteArray> bytes = readBoundedFile(t.scenarioFile, files::kScenarios);
        if (!bytes)
            return bytes.error();
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &parseError);
        if (parseError.error != QJsonParseError::NoError || !doc.isArray())
            return inFile("expected a JSON list of scenarios like [\"\", \"2:stuck=0\"]");
        const QJsonArray list = doc.array();
        for (qsizetype i = 0; i < list.size(); ++i) {
            const auto scenario = FailureScenario::parse(list.at(i).toString().toStdString(), moduleCount);
            if (!list.at(i).isString() || !scenario)
                return inFile("scenario " + std::to_string(i + 1) + ": "
                              + (list.at(i).isString() ? scenario.error().message : "not a string"));
            t.scenarios.push_back(*scenario);
        }
        if (t.scenarios.empty())
            return inFile("the list of scenarios is empty");
        return t;
    }
    const auto parts = split(text, ':');
    const std::string_view mode = parts.front();
    if (mode == "all" && parts.size() == 2)
        t.mode = Mode::All;
    else if ((mode == "random" || mode == "worst") && parts.size() == 3)
        t.mode = mode == "random" ? Mode::Random : Mode::Worst;
    else
        return fail("expected none, all:K, random:K:N, worst:K:N or scenarios:FILE, got '" + std::string(text) + "'");
    if (!parseInt(parts[1], t.maxFailed) || t.maxFailed < 1 || t.maxFailed > moduleCount)
        return fail("K must be 1.." + std::to_string(moduleCount) + " failed modules, got '" + std::string(parts[1]) + "'");
    if (parts.size() == 3) {
        const int total = static_cast<int>(stuckCombinations(moduleCount, t.maxFailed).size());
        if (!parseInt(parts[2], t.count) || t.count < 1 || t.count > total)
            return fail("N must be 1.." + std::to_string(total) + " scenarios, got '" + std::string(parts[2]) + "'");
    }
    return t;
}

std::string FailureTraining::toString() const
{
    switch (mode) {
    case Mode::None: return "none";
    case Mode::Scenarios: return "scenarios:" + scenarioFile;
    case Mode::All: return "all:" + std::to_string(maxFailed);
    case Mode::Random: return "random:" + std::to_string(maxFailed) + ":" + std::to_string(count);
    case Mode::Worst: return "worst:" + std::to_string(maxFailed) + ":" + std::to_string(count);
    }
    return "none";
}

} // namespace loco
