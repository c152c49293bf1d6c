// SPDX-License-Identifier: GPL-3.0-or-later
#include "shaperun.h"

#include "optim/optimizationrequest.h"
#include "organism/gridparser.h"
#include "organism/gridwriter.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

// The physics, task, CPG, evaluation seconds and seed in the optimization
// request's own JSON form, so they read back with its checks.
OptimizationRequest requestOf(const ShapeSearchSettings &s)
{
    OptimizationRequest request;
    request.kind = s.kind;
    request.task = s.task;
    request.weights = s.weights;
    request.sim = s.sim;
    request.seconds = s.seconds;
    request.seed = s.seed;
    return request;
}

QJsonObject gaitObject(const Gait &gait)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(gait))).object();
}

QJsonObject settingsToJson(const ShapeSearchSettings &s)
{
    QJsonObject out{
        {QStringLiteral("modules"), s.modules},
        {QStringLiteral("min_modules"), s.minModules},
        {QStringLiteral("orientations"), QString::fromStdString(s.orientations.text())},
        {QStringLiteral("first_budget"), static_cast<double>(s.firstBudget)},
        {QStringLiteral("final_budget"), static_cast<double>(s.finalBudget)},
        {QStringLiteral("drop_below"), s.dropBelow},
        {QStringLiteral("population"), s.population},
        {QStringLiteral("total_evaluations"), static_cast<double>(s.totalEvaluations)},
        {QStringLiteral("minutes"), s.minutes},
        {QStringLiteral("failures"), QString::fromStdString(s.failures)},
        {QStringLiteral("failure_score"), s.worstFailure ? QStringLiteral("worst") : QStringLiteral("mean")},
        {QStringLiteral("failure_weight"), s.failureWeight},
        {QStringLiteral("module_penalty"), s.modulePenalty},
        {QStringLiteral("request"), requestOf(s).toJson()},
    };
    if (s.start)
        out.insert(QStringLiteral("start"), QString::fromStdString(writeGrid(*s.start)));
    return out;
}

QJsonObject shapeToJson(const ShapeResult &r)
{
    QJsonObject out{
        {QStringLiteral("key"), QString::fromStdString(r.key)},
        {QStringLiteral("grid"), QString::fromStdString(writeGrid(r.organism))},
        {QStringLiteral("order"), r.order},
        {QStringLiteral("generation"), r.generation},
        {QStringLiteral("origin"), QString::fromStdString(r.origin)},
        {QStringLiteral("gait"), gaitObject(r.gait)},
        {QStringLiteral("score"), r.score},
        {QStringLiteral("healthy_fitness"), r.healthyFitness},
        {QStringLiteral("healthy_dx"), r.healthyDx},
        {QStringLiteral("evaluations"), static_cast<double>(r.evaluations)},
        {QStringLiteral("budget"), static_cast<double>(r.budget)},
        {QStringLiteral("dropped"), r.dropped},
    };
    if (r.worstFailureDx) {
        out.insert(QStringLiteral("worst_failure_dx"), *r.worstFailureDx);
        out.insert(QStringLiteral("worst_failure"), QString::fromStdString(r.worstFailure));
    }
    return out;
}

// Reads an organism's .grid text; the parser's first error names what is wrong.
std::optional<Organism> readGrid(const QJsonValue &value, QString &why)
{
    if (!value.isString()) {
        why = QStringLiteral("must be the text of a .grid file");
        return std::nullopt;
    }
    const std::string text = value.toString().toStdString();
    GridParseResult parsed = parseGrid(text, "grid");
    if (!parsed.ok()) {
        const Error &e = parsed.errors.front();
        why = QStringLiteral("line %1: %2").arg(e.line).arg(QString::fromStdString(e.message));
        return std::nullopt;
    }
    return std::move(parsed.organism);
}

// A whole number from `least` up to a billion: any larger count is no
// setting a search would take, and would not fit the int it is read into.
bool isCount(const QJsonValue &v, double least)
{
    const double d = v.toDouble();
    return v.isDouble() && std::isfinite(d) && d >= least && d <= 1e9 && std::floor(d) == d;
}

} // namespace

std::vector<const ShapeResult *> ShapeRun::ranking() const
{
    std::vector<const ShapeResult *> ranked;
    ranked.reserve(shapes.size());
    for (const ShapeResult &s : shapes)
        ranked.push_back(&s);
    std::stable_sort(ranked.begin(), ranked.end(), [](const ShapeResult *a, const ShapeResult *b) {
        if (a->score != b->score)
            return a->score > b->score;
        if (a->organism.moduleCount() != b->organism.moduleCount())
            return a->organism.moduleCount() < b->organism.moduleCount();
        return a->order < b->order;
    });
    return ranked;
}

const ShapeResult *ShapeRun::find(const std::string &key) const
{
    const auto it = std::find_if(shapes.begin(), shapes.end(), [&key](const ShapeResult &s) { return s.key == key; });
    return it == shapes.end() ? nullptr : &*it;
}

void ShapeRun::update(ShapeResult shape)
{
    const auto it = std::find_if(shapes.begin(), shapes.end(), [&shape](const ShapeResult &s) { return s.key == shape.key; });
    if (it == shapes.end())
        shapes.push_back(std::move(shape));
    else
        *it = std::move(shape);
}

QJsonObject shapeRunToJson(const ShapeRun &run)
{
    QJsonArray shapes;
    for (const ShapeResult &s : run.shapes)
        shapes.append(shapeToJson(s));
    QJsonObject out{{QStringLiteral("settings"), settingsToJson(run.settings)},
                    {QStringLiteral("shapes"), shapes},
                    {QStringLiteral("complete"), run.complete}};
    if (!run.state.isEmpty())
        out.insert(QStringLiteral("state"), run.state);
    return out;
}

std::optional<ShapeRun> shapeRunFromJson(const QJsonObject &object, QString *error)
{
    auto fail = [error](const QString &what) {
        if (error)
            *error = what;
        return std::optional<ShapeRun>();
    };
    ShapeRun run;
    ShapeSearchSettings &s = run.settings;
    const QJsonObject settings = object.value(QStringLiteral("settings")).toObject();
    const auto count = [&settings](const char *key, auto &value, double least) {
        const QJsonValue v = settings.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!isCount(v, least))
            return false;
        value = static_cast<std::remove_reference_t<decltype(value)>>(v.toDouble());
        return true;
    };
    const auto number = [&settings](const char *key, double &value) {
        const QJsonValue v = settings.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return false;
        value = v.toDouble();
        return true;
    };
    for (const auto &[key, ok] : {std::pair{"modules", count("modules", s.modules, 1)},
                                  std::pair{"min_modules", count("min_modules", s.minModules, 0)},
                                  std::pair{"first_budget", count("first_budget", s.firstBudget, 1)},
                                  std::pair{"final_budget", count("final_budget", s.finalBudget, 1)},
                                  std::pair{"population", count("population", s.population, 1)},
                                  std::pair{"total_evaluations", count("total_evaluations", s.totalEvaluations, 0)},
                                  std::pair{"drop_below", number("drop_below", s.dropBelow)},
                                  std::pair{"minutes", number("minutes", s.minutes)},
                                  std::pair{"failure_weight", number("failure_weight", s.failureWeight)},
                                  std::pair{"module_penalty", number("module_penalty", s.modulePenalty)}})
        if (!ok)
            return fail(QStringLiteral("settings.%1 must be a number in range").arg(QLatin1String(key)));
    if (settings.contains(QStringLiteral("orientations"))) {
        const auto allowed = OrientationSet::parse(settings.value(QStringLiteral("orientations")).toString().toStdString());
        if (!allowed)
            return fail(QStringLiteral("settings.orientations: %1").arg(QString::fromStdString(allowed.error().message)));
        s.orientations = *allowed;
    }
    const QString failures = settings.value(QStringLiteral("failures")).toString(QStringLiteral("none"));
    if (failures != QLatin1String("none") && failures != QLatin1String("single"))
        return fail(QStringLiteral("settings.failures must be \"none\" or \"single\""));
    s.failures = failures.toStdString();
    const QString score = settings.value(QStringLiteral("failure_score")).toString(QStringLiteral("worst"));
    if (score != QLatin1String("worst") && score != QLatin1String("mean"))
        return fail(QStringLiteral("settings.failure_score must be \"worst\" or \"mean\""));
    s.worstFailure = score == QLatin1String("worst");
    if (settings.contains(QStringLiteral("start"))) {
        QString why;
        auto start = readGrid(settings.value(QStringLiteral("start")), why);
        if (!start)
            return fail(QStringLiteral("settings.start: ") + why);
        s.start = std::move(*start);
    }
    const auto request = OptimizationRequest::fromJson(settings.value(QStringLiteral("request")).toObject());
    if (!request)
        return fail(QStringLiteral("settings.request: %1").arg(request.error().text()));
    s.kind = request->kind;
    s.task = request->task;
    s.weights = request->weights;
    s.sim = request->sim;
    s.seconds = request->seconds;
    s.seed = request->seed;

    const QJsonArray shapes = object.value(QStringLiteral("shapes")).toArray();
    for (qsizetype i = 0; i < shapes.size(); ++i) {
        const QJsonObject e = shapes.at(i).toObject();
        const QString where = QStringLiteral("shapes[%1].").arg(i);
        ShapeResult r;
        r.key = e.value(QStringLiteral("key")).toString().toStdString();
        if (r.key.empty())
            return fail(where + QStringLiteral("key is missing"));
        QString why;
        auto organism = readGrid(e.value(QStringLiteral("grid")), why);
        if (!organism)
            return fail(where + QStringLiteral("grid: ") + why);
        r.organism = std::move(*organism);
        const QByteArray gaitJson = QJsonDocument(e.value(QStringLiteral("gait")).toObject()).toJson();
        auto gait = gaitFromJson(std::string_view(gaitJson.constData(), static_cast<std::size_t>(gaitJson.size())), "gait");
        if (!gait)
            return fail(where + QStringLiteral("gait: ") + QString::fromStdString(gait.error().message));
        r.gait = std::move(*gait);
        if (r.gait.moduleCount != r.organism.moduleCount())
            return fail(where + QStringLiteral("gait: it drives %1 modules, the shape has %2")
                                    .arg(r.gait.moduleCount)
                                    .arg(r.organism.moduleCount()));
        for (const char *key : {"score", "healthy_fitness", "healthy_dx", "order", "evaluations", "budget"})
            if (!e.value(QLatin1String(key)).isDouble() || !std::isfinite(e.value(QLatin1String(key)).toDouble()))
                return fail(where + QLatin1String(key) + QStringLiteral(" must be a number"));
        r.order = e.value(QStringLiteral("order")).toInt();
        r.generation = e.value(QStringLiteral("generation")).toInt();
        r.origin = e.value(QStringLiteral("origin")).toString().toStdString();
        r.score = e.value(QStringLiteral("score")).toDouble();
        r.healthyFitness = e.value(QStringLiteral("healthy_fitness")).toDouble();
        r.healthyDx = e.value(QStringLiteral("healthy_dx")).toDouble();
        r.evaluations = static_cast<long long>(e.value(QStringLiteral("evaluations")).toDouble());
        r.budget = static_cast<long long>(e.value(QStringLiteral("budget")).toDouble());
        r.dropped = e.value(QStringLiteral("dropped")).toBool();
        if (e.contains(QStringLiteral("worst_failure_dx"))) {
            const QJsonValue v = e.value(QStringLiteral("worst_failure_dx"));
            if (!v.isDouble() || !std::isfinite(v.toDouble()))
                return fail(where + QStringLiteral("worst_failure_dx must be a number"));
            r.worstFailureDx = v.toDouble();
            r.worstFailure = e.value(QStringLiteral("worst_failure")).toString().toStdString();
        }
        if (run.find(r.key))
            return fail(where + QStringLiteral("key: the shape is in the list twice"));
        run.shapes.push_back(std::move(r));
    }
    run.state = object.value(QStringLiteral("state")).toObject();
    run.complete = object.value(QStringLiteral("complete")).toBool();
    return run;
}

} // namespace loco
