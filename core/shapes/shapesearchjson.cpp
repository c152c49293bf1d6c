// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapesearchjson.h"

#include "gait/simconfigjson.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace loco {

namespace {

QString qs(const std::string &text)
{
    return QString::fromStdString(text);
}

} // namespace

std::string jsonText(const QJsonValue &value)
{
    const QJsonDocument doc = value.isObject() ? QJsonDocument(value.toObject())
                              : value.isArray() ? QJsonDocument(value.toArray())
                                                : QJsonDocument(QJsonArray{value});
    std::string text = doc.toJson(QJsonDocument::Compact).toStdString();
    if (!value.isObject() && !value.isArray() && text.size() >= 2)
        text = text.substr(1, text.size() - 2); // [x] -> x
    return text;
}

QJsonObject shapeSearchSettingsToJson(const ShapeSearchSettings &s)
{
    return QJsonObject{
        {QStringLiteral("modules"), s.modules},
        {QStringLiteral("min_modules"), s.minModules > 0 ? s.minModules : s.modules},
        {QStringLiteral("orientations"), qs(s.orientations.text())},
        {QStringLiteral("start"), s.start ? QJsonValue(qs(writeGrid(*s.start))) : QJsonValue()},
        {QStringLiteral("first_budget"), QString::number(s.firstBudget)},
        {QStringLiteral("final_budget"), QString::number(s.finalBudget)},
        {QStringLiteral("drop_below"), s.dropBelow},
        {QStringLiteral("population"), s.population},
        {QStringLiteral("failures"), qs(s.failures)},
        {QStringLiteral("aggregate"), s.worstFailure ? QStringLiteral("worst") : QStringLiteral("mean")},
        {QStringLiteral("failure_weight"), s.failureWeight},
        {QStringLiteral("module_penalty"), s.modulePenalty},
        {QStringLiteral("cpg"), qs(std::string(cpgKindName(s.kind)))},
        {QStringLiteral("task"), qs(std::string(taskName(s.task)))},
        {QStringLiteral("weights"), QJsonObject{{QStringLiteral("a"), s.weights.a}, {QStringLiteral("b"), s.weights.b}}},
        {QStringLiteral("sim_config"), simConfigToJson(s.sim)},
        {QStringLiteral("seconds"), s.seconds},
        {QStringLiteral("seed"), QString::number(s.seed)},
    };
}

QJsonObject shapeSearchLimitsToJson(const ShapeSearchSettings &s)
{
    return QJsonObject{{QStringLiteral("evaluations"), QString::number(s.totalEvaluations)},
                       {QStringLiteral("minutes"), s.minutes}};
}

QJsonObject shapeResultToJson(const ShapeResult &shape, const std::vector<double> &levelScores, bool withCheckpoint)
{
    QJsonArray scores;
    for (const double v : levelScores)
        scores.append(v);
    QJsonObject o{
        {QStringLiteral("name"), qs(shape.organism.name())},
        {QStringLiteral("key"), qs(shape.key)},
        {QStringLiteral("grid"), qs(writeGrid(shape.organism))},
        {QStringLiteral("modules"), shape.organism.moduleCount()},
        {QStringLiteral("order"), shape.order},
        {QStringLiteral("generation"), shape.generation},
        {QStringLiteral("origin"), qs(shape.origin)},
        {QStringLiteral("score"), shape.score},
        {QStringLiteral("healthy_fitness"), shape.healthyFitness},
        {QStringLiteral("healthy_dx"), shape.healthyDx},
        {QStringLiteral("worst_failure"), shape.worstFailure.empty() ? QJsonValue() : QJsonValue(qs(shape.worstFailure))},
        {QStringLiteral("worst_failure_dx"), shape.worstFailureDx ? QJsonValue(*shape.worstFailureDx) : QJsonValue()},
        {QStringLiteral("evaluations"), QString::number(shape.evaluations)},
        {QStringLiteral("budget"), QString::number(shape.budget)},
        {QStringLiteral("dropped"), shape.dropped},
        {QStringLiteral("level_scores"), scores},
    };
    if (withCheckpoint) {
        o.insert(QStringLiteral("gait"), QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(shape.gait))).object());
        if (!shape.checkpoint.isEmpty())
            o.insert(QStringLiteral("checkpoint"), shape.checkpoint);
    }
    return o;
}

Result<std::pair<ShapeResult, std::vector<double>>> shapeResultFromJson(const QJsonObject &o)
{
    ShapeResult s;
    s.key = o.value(QStringLiteral("key")).toString().toStdString();
    const std::string name = o.value(QStringLiteral("name")).toString().toStdString();
    const GridParseResult parsed = parseGrid(o.value(QStringLiteral("grid")).toString().toStdString(), name + ".grid");
    if (!parsed.ok())
        return plainError("shape '" + name + "': " + parsed.errors.front().message);
    s.organism = parsed.organism;
    s.order = o.value(QStringLiteral("order")).toInt();
    s.generation = o.value(QStringLiteral("generation")).toInt();
    s.origin = o.value(QStringLiteral("origin")).toString().toStdString();
    s.score = o.value(QStringLiteral("score")).toDouble();
    s.healthyFitness = o.value(QStringLiteral("healthy_fitness")).toDouble();
    s.healthyDx = o.value(QStringLiteral("healthy_dx")).toDouble();
    if (o.value(QStringLiteral("worst_failure_dx")).isDouble())
        s.worstFailureDx = o.value(QStringLiteral("worst_failure_dx")).toDouble();
    s.worstFailure = o.value(QStringLiteral("worst_failure")).toString().toStdString();
    bool evaluationsOk = false, budgetOk = false;
    s.evaluations = o.value(QStringLiteral("evaluations")).toString().toLongLong(&evaluationsOk);
    s.budget = o.value(QStringLiteral("budget")).toString().toLongLong(&budgetOk);
    if (!evaluationsOk || !budgetOk || s.key.empty())
        return plainError("shape '" + name + "': bad key, evaluations or budget");
    s.dropped = o.value(QStringLiteral("dropped")).toBool();
    auto gait = gaitFromJson(
        QJsonDocument(o.value(QStringLiteral("gait")).toObject()).toJson(QJsonDocument::Compact).toStdString(),
        name + ".gait.json");
    if (!gait)
        return plainError("shape '" + name + "': its gait: " + gait.error().message);
    s.gait = std::move(*gait);
    s.checkpoint = o.value(QStringLiteral("checkpoint")).toObject();
    std::vector<double> scores;
    for (const QJsonValue &v : o.value(QStringLiteral("level_scores")).toArray())
        scores.push_back(v.toDouble());
    return std::pair<ShapeResult, std::vector<double>>{std::move(s), std::move(scores)};
}

} // namespace loco
