// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizationrequest.h"

#include "gait/simconfigjson.h"
#include "qtstring.h"

#include <QJsonArray>

#include <cmath>

namespace loco {

namespace {

RequestError problemAt(const char *key, const QString &message)
{
    return RequestError{key, message};
}

// An absent or null "sim_ranges" leaves `out` as it is.
Result<void> rangesFrom(const QJsonValue &value, std::optional<PhysicsRanges> &out)
{
    if (value.isUndefined() || value.isNull())
        return success();
    if (!value.isObject())
        return plainError("must be an object like {\"friction\": [0.5, 1.2], \"samples\": 4}");
    auto ranges = PhysicsRanges::fromJson(value.toObject());
    if (!ranges)
        return ranges.error();
    out = *ranges;
    return success();
}

bool isWhole(double v, double lower, double upper)
{
    return v >= lower && v <= upper && v == std::floor(v);
}

} // namespace

RunBudget OptimizationRequest::budget() const
{
    RunBudget b;
    b.iterations = iterations;
    b.evaluations = evaluations;
    b.wallSeconds = minutes * 60.0;
    return b;
}

MethodOptions OptimizationRequest::methodOptions() const
{
    MethodOptions o;
    o.rMin = rMin;
    o.trueEvaluationFloor = trueEvaluationFloor;
    o.vmax = vmax;
    o.coefficients = coefficients;
    o.structuredStarts = structuredStarts;
    return o;
}

EvaluationSettings OptimizationRequest::evaluationSettings() const
{
    EvaluationSettings s;
    s.task = task;
    s.weights = weights;
    s.duration = seconds;
    return s;
}

Result<void, RequestError> OptimizationRequest::validate() const
{
    if (!isMethod(method))
        return problemAt("method", tr("must be pso, fe-pso, ga, fe-ga, cmaes or hybrid, not \"%1\"").arg(qs(method)));
    if (!(seconds > 0 && seconds <= 600))
        return problemAt("seconds", tr("must be in (0, 600] s"));
    if (iterations < 0 || iterations > 1000000)
        return problemAt("iterations", tr("must be a whole number 0..1000000"));
    if (evaluations < 0 || evaluations > 1000000000)
        return problemAt("evaluations", tr("must be a whole number 0..1000000000"));
    if (!(minutes >= 0 && minutes <= 100000))
        return problemAt("minutes", tr("must be in [0, 100000]"));
    if (iterations == 0 && evaluations == 0 && minutes == 0)
        return problemAt("iterations", tr("give a budget: iterations, true evaluations or minutes"));
    if (threads < 0 || threads > 256)
        return problemAt("threads", tr("must be 0 (all cores) .. 256"));
    if (!(std::isfinite(weights.a) && std::isfinite(weights.b) && weights.a >= 0 && weights.b >= 0 && weights.a <= 1000
          && weights.b <= 1000))
        return problemAt("weights", tr("a and b must be in [0, 1000]"));
    if (rMin && !(*rMin >= 0 && *rMin <= 1))
        return problemAt("r_min", tr("must be in [0, 1]"));
    if (trueEvaluationFloor && !(*trueEvaluationFloor >= 0 && *trueEvaluationFloor <= 1))
        return problemAt("true_evaluation_floor", tr("must be in [0, 1]"));
    if (vmax && !(*vmax > 0 && *vmax <= 1))
        return problemAt("vmax", tr("must be in (0, 1]"));
    if (auto checked = coefficients.check(method); !checked)
        return checked.error();
    if (mirrorSharing && kind != CpgKind::Sine)
        return problemAt("sharing", tr("mirror applies to the sine CPG only"));
    if (structuredStarts && method != "cmaes")
        return problemAt("starts", tr("structured applies to cmaes only; use random with %1").arg(qs(method)));
    for (const SimConfigField &f : simConfigFields()) {
        if (auto checked = checkFieldValue(f, fieldValue(sim, f)); !checked)
            return RequestError{std::string("sim.") + f.name, qs(checked.error().message)};
    }
    if (auto valid = validateSimConfig(sim); !valid)
        return RequestError{"sim", qs(valid.error().message)};
    return {};
}

Result<FailureTraining, RequestError> OptimizationRequest::training(int moduleCount) const
{
    auto fail = [&](const QString &message) { return RequestError{scenarios ? "scenarios" : "failures", message}; };
    FailureTraining t;
    if (scenarios) {
        if (scenarios->empty())
            return fail(tr("The list of training scenarios is empty."));
        for (const FailureScenario &s : *scenarios) {
            for (const auto &entry : s.failures()) {
                if (entry.first < 1 || entry.first > moduleCount)
                    return fail(tr("Training scenario \"%1\" names module %2, but the robot has %3 modules.")
                                    .arg(qs(s.toString()))
                                    .arg(entry.first)
                                    .arg(moduleCount));
            }
        }
        t.mode = FailureTraining::Mode::Scenarios;
        t.scenarios = *scenarios;
        t.scenarioFile = scenarioSource; // recorded in results and checkpoints: where the list came from
    } else {
        auto parsed = FailureTraining::parse(failures, moduleCount); // scenarios:FILE reads the file here
        if (!parsed)
            return fail(tr("Failure training \"%1\": %2").arg(qs(failures), qs(parsed.error().message)));
        t = *parsed;
    }
    t.aggregate = aggregate;
    return t;
}

Result<LocomotionProblem, RequestError> OptimizationRequest::problem(const Organism &organism) const
{
    if (auto valid = validate(); !valid)
        return valid.error();
    auto t = training(organism.moduleCount());
    if (!t)
        return t.error();
    if (mirrorSharing && !MirrorSharing::forOrganism(organism))
        return RequestError{"sharing", tr("robot \"%1\" has no modules that mirror each other across its long axis")
                                           .arg(qs(organism.name()))};
    LocomotionProblem p(organism, kind, evaluationSettings(), sim, *t, mirrorSharing);
    if (simRanges)
        p.spreadOver(*simRanges, seed);
    return p;
}

QString OptimizationRequest::shortName() const
{
    return qs(method) + QLatin1Char(' ') + qs(cpgKindName(kind));
}

QJsonObject OptimizationRequest::toJson() const
{
    QJsonObject o{
        {QStringLiteral("cpg"), qs(cpgKindName(kind))},
        {QStringLiteral("method"), qs(method)},
        {QStringLiteral("task"), qs(taskName(task))},
        {QStringLiteral("weights"), QJsonObject{{QStringLiteral("a"), weights.a}, {QStringLiteral("b"), weights.b}}},
        {QStringLiteral("sim"), simConfigToJson(sim)},
        {QStringLiteral("iterations"), iterations},
        {QStringLiteral("evaluations"), static_cast<double>(evaluations)},
        {QStringLiteral("minutes"), minutes},
        {QStringLiteral("seconds"), seconds},
        {QStringLiteral("seed"), QString::number(seed)}, // a string: JSON numbers lose 64-bit seeds
        {QStringLiteral("threads"), threads},
        {QStringLiteral("failures"), qs(failures)},
        {QStringLiteral("aggregate"), qs(aggregateName(aggregate))},
        {QStringLiteral("starts"), structuredStarts ? QStringLiteral("structured") : QStringLiteral("random")},
        {QStringLiteral("sharing"), mirrorSharing ? QStringLiteral("mirror") : QStringLiteral("none")},
    };
    if (rMin)
        o.insert(QStringLiteral("r_min"), *rMin);
    if (trueEvaluationFloor)
        o.insert(QStringLiteral("true_evaluation_floor"), *trueEvaluationFloor);
    if (vmax)
        o.insert(QStringLiteral("vmax"), *vmax);
    coefficients.insertInto(o);
    if (scenarios) {
        QJsonArray list;
        for (const FailureScenario &s : *scenarios)
            list.append(qs(s.toString()));
        o.insert(QStringLiteral("scenarios"), list);
        o.insert(QStringLiteral("scenario_source"), qs(scenarioSource));
    }
    if (simRanges) // only then: a request without ranges writes what it always wrote
        o.insert(QStringLiteral("sim_ranges"), simRanges->toJson());
    return o;
}

Result<OptimizationRequest, RequestError> OptimizationRequest::fromJson(const QJsonObject &o)
{
    OptimizationRequest s;
    auto bad = [&](const std::string &key, const QString &why) { return RequestError{key, why}; };
    auto text = [&](const char *key, const char *fallback) {
        const QJsonValue v = o.value(QLatin1String(key));
        return v.isUndefined() ? std::string(fallback) : v.toString().toStdString();
    };
    auto number = [&](const char *key, double fallback, bool &ok) {
        const QJsonValue v = o.value(QLatin1String(key));
        ok = v.isUndefined() || v.isDouble();
        return v.isDouble() ? v.toDouble() : fallback;
    };
    bool ok = true;

    const auto kind = cpgKindFromName(text("cpg", "sine"));
    if (!kind)
        return bad("cpg", tr("must be %1").arg(qs(cpgKindChoices())));
    s.kind = *kind;
    s.method = text("method", std::string(kDefaultMethod).c_str());
    const auto task = taskFromName(text("task", "forward"));
    if (!task)
        return bad("task", tr("must be forward, backward, rotate-left or rotate-right"));
    s.task = *task;

    const QJsonValue weights = o.value(QStringLiteral("weights"));
    if (!weights.isUndefined()) {
        const QJsonObject w = weights.toObject();
        const QJsonValue a = w.value(QStringLiteral("a")), b = w.value(QStringLiteral("b"));
        if (!weights.isObject() || !(a.isUndefined() || a.isDouble()) || !(b.isUndefined() || b.isDouble()))
            return bad("weights", tr("must be {\"a\": A, \"b\": B} with numbers"));
        s.weights.a = a.toDouble(s.weights.a);
        s.weights.b = b.toDouble(s.weights.b);
    }
    const QJsonValue sim = o.value(QStringLiteral("sim"));
    if (!sim.isUndefined()) {
        if (!sim.isObject())
            return bad("sim", tr("must be an object of physics settings"));
        const QJsonObject simObject = sim.toObject();
        for (auto it = simObject.begin(); it != simObject.end(); ++it) {
            if (!simConfigField(it.key().toStdString()) && it.key() != QLatin1String("solver"))
                return bad("sim." + it.key().toStdString(), tr("is not a physics setting"));
            if (const SimConfigField *f = simConfigField(it.key().toStdString())) {
                if (!it.value().isDouble())
                    return bad("sim." + it.key().toStdString(), tr("must be a number"));
                if (auto checked = checkFieldValue(*f, it.value().toDouble()); !checked)
                    return bad("sim." + it.key().toStdString(), qs(checked.error().message));
            }
        }
        const auto config = simConfigFromJson(simObject);
        if (!config)
            return bad("sim", qs(config.error().message));
        s.sim = *config;
    }

    const double iterations = number("iterations", s.iterations, ok);
    if (!ok || !isWhole(iterations, 0, 1e6))
        return bad("iterations", tr("must be a whole number 0..1000000"));
    s.iterations = static_cast<int>(iterations);
    const double evaluations = number("evaluations", 0, ok);
    if (!ok || !isWhole(evaluations, 0, 1e9))
        return bad("evaluations", tr("must be a whole number 0..1000000000"));
    s.evaluations = static_cast<long long>(evaluations);
    s.minutes = number("minutes", 0, ok);
    if (!ok)
        return bad("minutes", tr("must be a number"));
    s.seconds = number("seconds", s.seconds, ok);
    if (!ok)
        return bad("seconds", tr("must be a number"));
    const QJsonValue seed = o.value(QStringLiteral("seed"));
    if (seed.isString()) {
        s.seed = seed.toString().toULongLong(&ok);
        if (!ok)
            return bad("seed", tr("must be a non-negative integer"));
    } else if (seed.isDouble() && isWhole(seed.toDouble(), 0, 9.007199254740991e15)) {
        s.seed = static_cast<std::uint64_t>(seed.toDouble());
    } else if (!seed.isUndefined()) {
        return bad("seed", tr("must be a non-negative integer"));
    }
    const double threads = number("threads", 0, ok);
    if (!ok || !isWhole(threads, 0, 256))
        return bad("threads", tr("must be 0 (all cores) .. 256"));
    s.threads = static_cast<int>(threads);
    for (auto [key, target] : {std::pair{"r_min", &s.rMin}, std::pair{"true_evaluation_floor", &s.trueEvaluationFloor},
                               std::pair{"vmax", &s.vmax}}) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            continue;
        if (!v.isDouble())
            return bad(key, tr("must be a number"));
        *target = v.toDouble();
    }
    if (auto read = MethodCoefficients::readFrom(o, s.coefficients); !read)
        return read.error();
    const std::string starts = text("starts", "random");
    if (starts != "random" && starts != "structured")
        return bad("starts", tr("must be random or structured"));
    s.structuredStarts = starts == "structured";
    const std::string sharing = text("sharing", "none");
    if (sharing != "none" && sharing != "mirror")
        return bad("sharing", tr("must be none or mirror"));
    s.mirrorSharing = sharing == "mirror";
    s.failures = text("failures", "none");
    const auto aggregate = aggregateFromName(text("aggregate", "sum"));
    if (!aggregate)
        return bad("aggregate", tr("must be sum, mean or min"));
    s.aggregate = *aggregate;
    const QJsonValue scenarios = o.value(QStringLiteral("scenarios"));
    if (!scenarios.isUndefined() && !scenarios.isNull()) {
        if (!scenarios.isArray())
            return bad("scenarios", tr("must be a list of scenario strings"));
        std::vector<FailureScenario> list;
        for (const QJsonValue &v : scenarios.toArray()) {
            const auto scenario = FailureScenario::parse(v.toString().toStdString(), 0);
            if (!v.isString() || !scenario)
                return bad("scenarios", tr("has a bad entry \"%1\"").arg(v.toString()));
            list.push_back(*scenario);
        }
        s.scenarios = std::move(list);
        s.scenarioSource = text("scenario_source", "studio");
    }
    if (auto ranges = rangesFrom(o.value(QStringLiteral("sim_ranges")), s.simRanges); !ranges)
        return bad("sim_ranges", qs(ranges.error().message));
    if (auto valid = s.validate(); !valid)
        return valid.error();
    return s;
}

Result<OptimizationRequest, RequestError> OptimizationRequest::fromCheckpoint(const QJsonObject &checkpoint,
                                                                            const OptimizationRequest &base)
{
    auto bad = [&](const std::string &key, const QString &why) {
        return RequestError{"checkpoint " + key, why};
    };
    const QJsonObject problem = checkpoint.value(QStringLiteral("problem")).toObject();
    OptimizationRequest r = base;
    const auto kind = cpgKindFromName(problem.value(QStringLiteral("cpg")).toString().toStdString());
    if (!kind)
        return bad("cpg", tr("must be %1").arg(qs(cpgKindChoices())));
    r.kind = *kind;
    const auto task = taskFromName(problem.value(QStringLiteral("task")).toString().toStdString());
    if (!task)
        return bad("task", tr("must be forward, backward, rotate-left or rotate-right"));
    r.task = *task;
    const QJsonArray weights = problem.value(QStringLiteral("weights")).toArray();
    if (weights.size() != 2 || !weights.at(0).isDouble() || !weights.at(1).isDouble())
        return bad("weights", tr("must be [a, b]"));
    r.weights = {weights.at(0).toDouble(), weights.at(1).toDouble()};
    r.seconds = problem.value(QStringLiteral("seconds")).toDouble(r.seconds);
    const auto sim = simConfigFromJson(problem.value(QStringLiteral("sim_config")).toObject());
    if (!sim)
        return bad("sim_config", qs(sim.error().message));
    r.sim = *sim;
    r.method = checkpoint.value(QStringLiteral("method")).toString().toStdString();
    bool ok = false;
    r.seed = checkpoint.value(QStringLiteral("seed")).toString().toULongLong(&ok);
    if (!ok)
        return bad("seed", tr("must be a non-negative integer"));
    const QJsonValue rMin = checkpoint.value(QStringLiteral("r_min"));
    r.rMin = rMin.isDouble() ? std::optional<double>(rMin.toDouble()) : std::nullopt;
    r.coefficients = {};
    if (auto read = MethodCoefficients::readFrom(checkpoint, r.coefficients); !read)
        return bad(read.error().key, read.error().message);
    r.mirrorSharing = problem.value(QStringLiteral("sharing")).toString() == QLatin1String("mirror");
    // A search from structured starts saves its state as "started" (startedoptimizer.h).
    r.structuredStarts = checkpoint.value(QStringLiteral("optimizer")).toObject().value(QStringLiteral("method")).toString()
                         == QLatin1String("started");
    const auto aggregate = aggregateFromName(problem.value(QStringLiteral("aggregate")).toString().toStdString());
    if (!aggregate)
        return bad("aggregate", tr("must be sum, mean or min"));
    r.aggregate = *aggregate;
    const QString failures = problem.value(QStringLiteral("failures")).toString();
    r.scenarios.reset();
    if (failures.startsWith(QLatin1String("scenarios:"))) {
        std::vector<FailureScenario> list;
        for (const QJsonValue &v : problem.value(QStringLiteral("scenarios")).toArray()) {
            auto scenario = FailureScenario::parse(v.toString().toStdString(), 0);
            if (!scenario)
                return bad("scenarios", tr("has a bad entry \"%1\": %2").arg(v.toString(), qs(scenario.error().message)));
            list.push_back(*scenario);
        }
        r.scenarios = std::move(list);
        r.scenarioSource = failures.mid(10).toStdString();
    } else {
        r.failures = failures.toStdString();
    }
    r.simRanges.reset();
    if (auto ranges = rangesFrom(problem.value(QStringLiteral("sim_ranges")), r.simRanges); !ranges)
        return bad("sim_ranges", qs(ranges.error().message));
    if (auto valid = r.validate(); !valid)
        return valid.error();
    return r;
}

} // namespace loco
