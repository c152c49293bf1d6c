// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurescommand.h"

#include "clisupport.h"
#include "exitcode.h"
#include "gaitsetup.h"
#include "optim/evaluator.h"
#include "optim/failurematrix.h"
#include "optim/failuretraining.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace loco::cli {

namespace {

std::vector<int> failedModules(const FailureScenario &s)
{
    std::vector<int> ids;
    for (const auto &[id, f] : s.failures())
        ids.push_back(id);
    return ids;
}

} // namespace

int runFailures(const QStringList &arguments)
{
    const QString verb = QStringLiteral("failures");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Score a gait under every combination of at most K modules stuck at 0, sorted by fitness, healthy first."));
    parser.addPositionalArgument(QStringLiteral("robot"), QStringLiteral("Robot file (.grid)."), QStringLiteral("ROBOT"));
    parser.addOptions({
        {QStringLiteral("gait"), QStringLiteral("Gait file (JSON)."), QStringLiteral("G")},
        {QStringLiteral("max-failed"), QStringLiteral("At most K failed modules (default 1)."), QStringLiteral("K")},
        {QStringLiteral("seconds"), QStringLiteral("Seconds of gait (default: the gait's)."), QStringLiteral("S")},
        {QStringLiteral("threads"), QStringLiteral("Evaluation threads (default 0: all cores)."), QStringLiteral("T")},
        {QStringLiteral("json"), QStringLiteral("Print a JSON object.")},
    });
    if (auto stop = parseVerbArguments(parser, arguments, verb))
        return *stop;
    if (parser.positionalArguments().size() != 1 || !parser.isSet(QStringLiteral("gait"))) {
        printUsageError(verb, QStringLiteral("usage: loco failures ROBOT --gait G --max-failed K"));
        return BadInput;
    }
    bool bad = false;
    const double maxFailed = numberOption(parser, QStringLiteral("max-failed"), verb, bad).value_or(1);
    const auto seconds = numberOption(parser, QStringLiteral("seconds"), verb, bad);
    const double threads = numberOption(parser, QStringLiteral("threads"), verb, bad).value_or(0);
    if (bad)
        return BadInput;
    auto loaded = loadRobotAndGait(parser.positionalArguments().front(), parser.value(QStringLiteral("gait")));
    if (!loaded)
        return BadInput;
    const int m = loaded->organism.moduleCount();
    if (maxFailed < 0 || maxFailed > m || maxFailed != int(maxFailed)) {
        printUsageError(verb, QStringLiteral("--max-failed must be 0..%1").arg(m));
        return BadInput;
    }
    const double duration = seconds.value_or(loaded->gait.duration);
    if (!(duration > 0 && duration <= 600)) {
        printUsageError(verb, QStringLiteral("--seconds must be in (0, 600]"));
        return BadInput;
    }
    const std::vector<FailureScenario> scenarios = stuckCombinations(m, static_cast<int>(maxFailed));
    Evaluator evaluator(static_cast<int>(threads));
    const std::vector<double> fitness =
        *fitnessUnderFailures(loaded->organism, loaded->gait, duration, scenarios, evaluator);

    // Healthy (scenario 0) first, then the rest by fitness, best first.
    std::vector<std::size_t> order(scenarios.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin() + 1, order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });

    if (parser.isSet(QStringLiteral("json"))) {
        QJsonArray rows;
        for (std::size_t i : order) {
            QJsonArray ids;
            for (int id : failedModules(scenarios[i]))
                ids.append(id);
            rows.append(QJsonObject{{QStringLiteral("failed"), ids},
                                    {QStringLiteral("scenario"), QString::fromStdString(scenarios[i].toString())},
                                    {QStringLiteral("fitness"), fitness[i]}});
        }
        const QJsonObject out{{QStringLiteral("robot"), QString::fromStdString(loaded->organism.name())},
                              {QStringLiteral("max_failed"), static_cast<int>(maxFailed)},
                              {QStringLiteral("seconds"), duration},
                              {QStringLiteral("scenarios"), rows}};
        std::fputs(QJsonDocument(out).toJson(QJsonDocument::Indented).constData(), stdout);
        return Success;
    }
    std::printf("%-16s %12s\n", "stuck modules", "fitness");
    for (std::size_t i : order) {
        std::string ids;
        for (int id : failedModules(scenarios[i]))
            ids += (ids.empty() ? "" : ",") + std::to_string(id);
        std::printf("%-16s %12.6f\n", ids.empty() ? "none (healthy)" : ids.c_str(), fitness[i]);
    }
    return Success;
}

} // namespace loco::cli
