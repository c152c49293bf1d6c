#include "optimizationsettings.h"

#include <QJsonArray>

namespace loco {

namespace {

QString qs(std::string_view s)
{
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace

RunBudget OptimizationSettings::budget() const
{
    RunBudget b;
    b.iterations = iterations;
    b.evaluations = evaluations;
    return b;
}

MethodOptions OptimizationSettings::methodOptions() const
{
    MethodOptions o;
    o.rMin = rMin;
    o.trueEvaluationFloor = trueEvaluationFloor;
    return o;
}

EvaluationSettings OptimizationSettings::evaluationSettings() const
{
    EvaluationSettings s;
    s.task = task;
    s.duration = seconds;
    return s;
}

std::optional<FailureTraining> OptimizationSettings::training(int moduleCount, QString *error) const
{
    FailureTraining t;
    if (scenarios) {
        if (scenarios->empty()) {
            fail(error, tr("The list of training scenarios is empty."));
            return std::nullopt;
        }
        for (const FailureScenario &s : *scenarios) {
            for (const auto &entry : s.failures()) {
                if (entry.first < 1 || entry.first > moduleCount) {
                    fail(error, tr("Training scenario \"%1\" names module %2, but the robot has %3 modules.")
                                    .arg(qs(s.toString()))
                                    .arg(entry.first)
                                    .arg(moduleCount));
                    return std::nullopt;
                }
            }
        }
        t.mode = FailureTraining::Mode::Scenarios;
        t.scenarios = *scenarios;
        t.scenarioFile = "studio"; // recorded in results and checkpoints: where the list came from
    } else {
        if (failures.starts_with("scenarios:")) {
            // Files are read by the CLI; the studio passes its lists explicitly.
            fail(error, tr("Failure training from a file is not supported here; give the scenarios instead."));
            return std::nullopt;
        }
        Error parseError;
        auto parsed = FailureTraining::parse(failures, moduleCount, parseError);
        if (!parsed) {
            fail(error, tr("Failure training \"%1\": %2").arg(qs(failures), qs(parseError.message)));
            return std::nullopt;
        }
        t = *parsed;
    }
    t.aggregate = aggregate;
    return t;
}

std::optional<LocomotionProblem> OptimizationSettings::problem(const Organism &organism, QString *error) const
{
    if (!isMethod(method)) {
        fail(error, tr("Unknown optimization method \"%1\".").arg(qs(method)));
        return std::nullopt;
    }
    if (!(seconds > 0 && seconds <= 600)) {
        fail(error, tr("The evaluation time must be in (0, 600] s."));
        return std::nullopt;
    }
    if (iterations <= 0 && evaluations <= 0) {
        fail(error, tr("Give a budget: a number of iterations or of true evaluations."));
        return std::nullopt;
    }
    auto t = training(organism.moduleCount(), error);
    if (!t)
        return std::nullopt;
    return LocomotionProblem(organism, kind, evaluationSettings(), SimConfig(), *t);
}

QString OptimizationSettings::shortName() const
{
    return qs(method) + QLatin1Char(' ') + qs(cpgKindName(kind));
}

QJsonObject OptimizationSettings::toJson() const
{
    QJsonObject o{
        {QStringLiteral("cpg"), qs(cpgKindName(kind))},
        {QStringLiteral("method"), qs(method)},
        {QStringLiteral("task"), qs(taskName(task))},
        {QStringLiteral("iterations"), iterations},
        {QStringLiteral("evaluations"), static_cast<double>(evaluations)},
        {QStringLiteral("seconds"), seconds},
        {QStringLiteral("seed"), QString::number(seed)}, // a string: JSON numbers lose 64-bit seeds
        {QStringLiteral("threads"), threads},
        {QStringLiteral("failures"), qs(failures)},
        {QStringLiteral("aggregate"), qs(aggregateName(aggregate))},
    };
    if (rMin)
        o.insert(QStringLiteral("r_min"), *rMin);
    if (trueEvaluationFloor)
        o.insert(QStringLiteral("true_evaluation_floor"), *trueEvaluationFloor);
    if (scenarios) {
        QJsonArray list;
        for (const FailureScenario &s : *scenarios)
            list.append(qs(s.toString()));
        o.insert(QStringLiteral("scenarios"), list);
    }
    return o;
}

std::optional<OptimizationSettings> OptimizationSettings::fromJson(const QJsonObject &o, QString *error)
{
    OptimizationSettings s;
    auto bad = [&](const char *key, const QString &why) {
        fail(error, tr("optimization settings: \"%1\" %2").arg(QLatin1String(key), why));
        return std::nullopt;
    };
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
        return bad("cpg", tr("must be %1").arg(QString::fromStdString(cpgKindChoices())));
    s.kind = *kind;
    s.method = text("method", "pso");
    if (!isMethod(s.method))
        return bad("method", tr("must be pso, fe-pso, ga, fe-ga, cmaes or hybrid"));
    const auto task = taskFromName(text("task", "forward"));
    if (!task)
        return bad("task", tr("must be forward, backward, rotate-left or rotate-right"));
    s.task = *task;

    const double iterations = number("iterations", s.iterations, ok);
    if (!ok || iterations < 0 || iterations > 1e6 || iterations != static_cast<int>(iterations))
        return bad("iterations", tr("must be a whole number 0..1000000"));
    s.iterations = static_cast<int>(iterations);
    const double evaluations = number("evaluations", 0, ok);
    if (!ok || evaluations < 0 || evaluations > 1e9 || evaluations != static_cast<long long>(evaluations))
        return bad("evaluations", tr("must be a whole number 0..1000000000"));
    s.evaluations = static_cast<long long>(evaluations);
    if (s.iterations == 0 && s.evaluations == 0)
        return bad("iterations", tr("and \"evaluations\" are both 0: no budget"));
    s.seconds = number("seconds", s.seconds, ok);
    if (!ok || !(s.seconds > 0 && s.seconds <= 600))
        return bad("seconds", tr("must be in (0, 600]"));
    const QJsonValue seed = o.value(QStringLiteral("seed"));
    if (seed.isString()) {
        s.seed = seed.toString().toULongLong(&ok);
        if (!ok)
            return bad("seed", tr("must be a non-negative integer"));
    } else if (seed.isDouble() && seed.toDouble() >= 0 && seed.toDouble() < 9.007199254740992e15) {
        s.seed = static_cast<std::uint64_t>(seed.toDouble());
    } else if (!seed.isUndefined()) {
        return bad("seed", tr("must be a non-negative integer"));
    }
    const double threads = number("threads", 0, ok);
    if (!ok || threads < 0 || threads > 256 || threads != static_cast<int>(threads))
        return bad("threads", tr("must be 0 (all cores) .. 256"));
    s.threads = static_cast<int>(threads);
    for (auto [key, target] : {std::pair{"r_min", &s.rMin}, std::pair{"true_evaluation_floor", &s.trueEvaluationFloor}}) {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined() || v.isNull())
            continue;
        if (!v.isDouble() || !(v.toDouble() >= 0 && v.toDouble() <= 1))
            return bad(key, tr("must be a number in [0, 1]"));
        *target = v.toDouble();
    }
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
            Error parseError;
            const auto scenario = FailureScenario::parse(v.toString().toStdString(), 0, parseError);
            if (!v.isString() || !scenario)
                return bad("scenarios", tr("has a bad entry \"%1\"").arg(v.toString()));
            list.push_back(*scenario);
        }
        s.scenarios = std::move(list);
    }
    return s;
}

} // namespace loco
