// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitresults.h"

#include <QCryptographicHash>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace loco {

namespace {

QJsonValue number(double value)
{
    return std::isfinite(value) ? QJsonValue(value) : QJsonValue(); // JSON has no NaN
}

bool readNumber(const QJsonObject &object, const char *key, double &out)
{
    const QJsonValue v = object.value(QLatin1String(key));
    if (v.isNull()) {
        out = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    if (!v.isDouble())
        return false;
    out = v.toDouble();
    return true;
}

} // namespace

double ScenarioFitness::worst() const
{
    const int at = worstIndex();
    return at < 0 ? std::numeric_limits<double>::quiet_NaN() : fitness[static_cast<std::size_t>(at)];
}

double ScenarioFitness::mean() const
{
    if (fitness.empty())
        return std::numeric_limits<double>::quiet_NaN();
    return std::accumulate(fitness.begin(), fitness.end(), 0.0) / static_cast<double>(fitness.size());
}

int ScenarioFitness::worstIndex() const
{
    if (fitness.empty())
        return -1;
    return static_cast<int>(std::min_element(fitness.begin(), fitness.end()) - fitness.begin());
}

QString resultsTool()
{
    return QStringLiteral("locostudio " LOCO_VERSION);
}

QByteArray gaitKey(const Gait &gait)
{
    return QCryptographicHash::hash(QByteArray::fromStdString(gaitToJson(gait)), QCryptographicHash::Sha256).toHex();
}

QJsonObject gaitResultsToJson(const GaitResults &results)
{
    QJsonObject object;
    if (results.healthy || results.scenarios)
        object.insert(QStringLiteral("tool"), results.tool);
    if (const auto &h = results.healthy)
        object.insert(QStringLiteral("healthy"), QJsonObject{{QStringLiteral("dx"), number(h->dx)},
                                                             {QStringLiteral("dy"), number(h->dy)},
                                                             {QStringLiteral("heading"), number(h->heading)},
                                                             {QStringLiteral("fitness"), number(h->fitness)},
                                                             {QStringLiteral("unstable"), h->unstable}});
    if (const auto &s = results.scenarios) {
        QJsonArray list;
        for (std::size_t i = 0; i < s->scenarios.size() && i < s->fitness.size(); ++i)
            list.append(QJsonArray{QString::fromStdString(s->scenarios[i].toString()), number(s->fitness[i])});
        object.insert(QStringLiteral("scenarios"),
                      QJsonObject{{QStringLiteral("source"), s->source == ScenarioFitness::Source::Training
                                                                 ? QStringLiteral("training")
                                                                 : QStringLiteral("failure-map")},
                                  {QStringLiteral("fitness"), list}});
    }
    if (const auto &r = results.robot)
        object.insert(QStringLiteral("robot"), QJsonObject{{QStringLiteral("dx"), number(r->dx)}});
    return object;
}

std::optional<GaitResults> gaitResultsFromJson(const QJsonObject &object, int moduleCount, QString *error)
{
    auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    GaitResults results;
    results.tool = object.value(QStringLiteral("tool")).toString();
    if (object.contains(QStringLiteral("healthy"))) {
        const QJsonObject h = object.value(QStringLiteral("healthy")).toObject();
        HealthyRun run;
        if (!readNumber(h, "dx", run.dx) || !readNumber(h, "dy", run.dy) || !readNumber(h, "heading", run.heading)
            || !readNumber(h, "fitness", run.fitness))
            return fail(QStringLiteral("results.healthy needs the numbers dx, dy, heading and fitness"));
        run.unstable = h.value(QStringLiteral("unstable")).toBool(false);
        results.healthy = run;
    }
    if (object.contains(QStringLiteral("scenarios"))) {
        const QJsonObject s = object.value(QStringLiteral("scenarios")).toObject();
        ScenarioFitness fitness;
        const QString source = s.value(QStringLiteral("source")).toString();
        if (source == QLatin1String("training"))
            fitness.source = ScenarioFitness::Source::Training;
        else if (source == QLatin1String("failure-map"))
            fitness.source = ScenarioFitness::Source::FailureMap;
        else
            return fail(QStringLiteral("results.scenarios.source must be \"training\" or \"failure-map\""));
        const QJsonArray list = s.value(QStringLiteral("fitness")).toArray();
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QJsonArray entry = list.at(i).toArray();
            std::optional<FailureScenario> scenario;
            std::string scenarioError;
            if (entry.size() == 2 && entry.at(0).isString()) {
                auto parsed = FailureScenario::parse(entry.at(0).toString().toStdString(), moduleCount);
                if (parsed)
                    scenario = std::move(*parsed);
                else
                    scenarioError = parsed.error().message;
            }
            const QJsonValue value = entry.at(1);
            if (!scenario || !(value.isDouble() || value.isNull()))
                return fail(QStringLiteral("results.scenarios.fitness[%1] must be [\"scenario\", fitness]%2")
                                .arg(i)
                                .arg(scenarioError.empty() ? QString()
                                                           : QStringLiteral(": ") + QString::fromStdString(scenarioError)));
            fitness.scenarios.push_back(*scenario);
            fitness.fitness.push_back(value.isNull() ? std::numeric_limits<double>::quiet_NaN() : value.toDouble());
        }
        if (fitness.scenarios.empty())
            return fail(QStringLiteral("results.scenarios.fitness is empty"));
        results.scenarios = std::move(fitness);
    }
    if (object.contains(QStringLiteral("robot"))) {
        RobotResult robot;
        const QJsonValue dx = object.value(QStringLiteral("robot")).toObject().value(QStringLiteral("dx"));
        if (!dx.isDouble())
            return fail(QStringLiteral("results.robot.dx must be a number (metres)"));
        robot.dx = dx.toDouble();
        results.robot = robot;
    }
    return results;
}

} // namespace loco
