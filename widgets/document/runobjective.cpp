// SPDX-License-Identifier: GPL-3.0-or-later
#include "runobjective.h"

#include "optim/locomotionproblem.h"

#include <QJsonArray>
#include <QStringList>

namespace loco {

namespace {

const QLatin1String kTaskKey("task");
const QLatin1String kWeightsKey("weights");
const QLatin1String kSecondsKey("seconds");
const QLatin1String kFailuresKey("failures");
const QLatin1String kAggregateKey("aggregate");
const QLatin1String kScenariosKey("scenarios");       // a checkpoint's listed scenarios
const QLatin1String kScenarioCountKey("scenario_count"); // a project's record

// How many scenarios a training written as `failures` scores each candidate
// under: 1 for none, N for random:K:N and worst:K:N, every combination of at
// most K stuck modules for all:K (0 without the module count), the list's
// length for scenarios:… (0 when not given).
int scenarioCount(const QString &failures, int moduleCount, int listed)
{
    const QStringList parts = failures.split(QLatin1Char(':'));
    const QString mode = parts.front();
    if (mode == QLatin1String("none"))
        return 1;
    if (mode == QLatin1String("scenarios"))
        return listed;
    bool ok = false;
    if ((mode == QLatin1String("random") || mode == QLatin1String("worst")) && parts.size() == 3) {
        const int n = parts[2].toInt(&ok);
        return ok && n > 0 ? n : 0;
    }
    if (mode == QLatin1String("all") && parts.size() == 2 && moduleCount > 0) {
        const int k = parts[1].toInt(&ok);
        return ok && k > 0 ? static_cast<int>(stuckCombinations(moduleCount, k).size()) : 0;
    }
    return 0;
}

QString text(std::string_view name)
{
    return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

RunObjective RunObjective::of(const LocomotionProblem &problem)
{
    const FailureTraining &t = problem.training();
    RunObjective o;
    o.recorded = true;
    o.task = problem.settings().task;
    o.weights = problem.settings().weights;
    o.seconds = problem.settings().duration;
    o.training = t.mode != FailureTraining::Mode::None;
    o.aggregate = t.aggregate;
    o.failures = t.toString();
    switch (t.mode) {
    case FailureTraining::Mode::None: o.scenarios = 1; break;
    case FailureTraining::Mode::Scenarios: o.scenarios = static_cast<int>(t.scenarios.size()); break;
    case FailureTraining::Mode::All:
        o.scenarios = static_cast<int>(stuckCombinations(problem.organism().moduleCount(), t.maxFailed).size());
        break;
    case FailureTraining::Mode::Random:
    case FailureTraining::Mode::Worst: o.scenarios = t.count; break;
    }
    return o;
}

RunObjective RunObjective::fromProblemIdentity(const QJsonObject &problem, int moduleCount)
{
    RunObjective o;
    const auto task = taskFromName(problem.value(kTaskKey).toString().toStdString());
    const QJsonArray weights = problem.value(kWeightsKey).toArray();
    const auto aggregate = aggregateFromName(problem.value(kAggregateKey).toString(QStringLiteral("sum")).toStdString());
    const QString failures = problem.value(kFailuresKey).toString(QStringLiteral("none"));
    if (!task || weights.size() != 2 || !weights[0].isDouble() || !weights[1].isDouble()
        || !problem.value(kSecondsKey).isDouble() || !aggregate)
        return o; // not a problem identity this version can read
    o.recorded = true;
    o.task = *task;
    o.weights = {weights[0].toDouble(), weights[1].toDouble()};
    o.seconds = problem.value(kSecondsKey).toDouble();
    o.failures = failures.toStdString();
    o.training = failures != QLatin1String("none");
    o.aggregate = *aggregate;
    o.scenarios = scenarioCount(failures, moduleCount, static_cast<int>(problem.value(kScenariosKey).toArray().size()));
    return o;
}

bool RunObjective::sameMeasure(const RunObjective &o) const
{
    if (!recorded || !o.recorded)
        return recorded == o.recorded;
    if (task != o.task || weights != o.weights || seconds != o.seconds || training != o.training)
        return false;
    if (!training)
        return true;
    // An unknown count is only known to match the same training.
    return aggregate == o.aggregate && scenarios == o.scenarios && (scenarios > 0 || failures == o.failures);
}

QJsonObject RunObjective::toJson() const
{
    if (!recorded)
        return {};
    return {{kTaskKey, text(taskName(task))},
            {kWeightsKey, QJsonArray{weights.a, weights.b}},
            {kSecondsKey, seconds},
            {kFailuresKey, QString::fromStdString(failures)},
            {kAggregateKey, text(aggregateName(aggregate))},
            {kScenarioCountKey, scenarios}};
}

RunObjective RunObjective::fromJson(const QJsonObject &object)
{
    RunObjective o = fromProblemIdentity(object);
    if (!o.recorded)
        return o;
    const QJsonValue count = object.value(kScenarioCountKey);
    if (!count.isDouble() || count.toInt(-1) < 0)
        return RunObjective();
    o.scenarios = count.toInt();
    return o;
}

} // namespace loco
