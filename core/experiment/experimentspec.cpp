// SPDX-License-Identifier: GPL-3.0-or-later
#include "experimentspec.h"
#include "textposition.h"

#include "cpg/cpgkind.h"
#include "fitness/task.h"
#include "optim/failuretraining.h"
#include "optim/optimizerfactory.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <set>

namespace loco {

namespace {

class SpecReader
{
public:
    SpecReader(const QByteArray &bytes, const std::string &file) : m_bytes(bytes), m_file(file) {}

    // An error at the first place `"key"` is written as a key, else at the whole file.
    Error at(const QString &key, const std::string &message) const
    {
        Error e{m_file, 0, 0, message};
        if (!key.isEmpty()) {
            const QRegularExpression re(QStringLiteral("\"%1\"\\s*:").arg(QRegularExpression::escape(key)));
            const QString text = QString::fromUtf8(m_bytes);
            const auto match = re.match(text);
            if (match.hasMatch()) {
                const auto offset = text.left(match.capturedStart()).toUtf8().size();
                std::tie(e.line, e.column) = lineColumnAt(m_bytes, offset);
            }
        }
        return e;
    }

private:
    const QByteArray &m_bytes;
    std::string m_file;
};

std::string keyList(std::initializer_list<const char *> keys)
{
    std::string list;
    for (const char *k : keys)
        list += (list.empty() ? "" : ", ") + std::string(k);
    return list;
}

bool isKnownSetting(const QString &name)
{
    if (name.startsWith(QLatin1String("sim.")))
        return simConfigField(name.mid(4).toStdString()) != nullptr;
    if (name == QLatin1String("weights.a") || name == QLatin1String("weights.b"))
        return true;
    return std::any_of(std::begin(kSettingNames), std::end(kSettingNames),
                       [&](const char *n) { return name == QLatin1String(n); });
}

// Why a weight a or b is refused (a message of no file).
Result<void> checkWeight(const QJsonValue &v)
{
    if (!v.isDouble() || !(v.toDouble() >= 0 && v.toDouble() <= 1000))
        return plainError("must be a number in [0, 1000]");
    return success();
}

// Checks one value of a setting (a message of no file).
Result<void> checkSettingValue(const std::string &name, const QJsonValue &v)
{
    if (name.starts_with("sim.")) {
        const SimConfigField *field = simConfigField(name.substr(4));
        if (!v.isDouble())
            return plainError(name + " values must be numbers");
        if (auto checked = checkFieldValue(*field, v.toDouble()); !checked)
            return plainError(name + " values " + checked.error().message);
    } else if (name == "weights.a" || name == "weights.b") {
        if (const auto checked = checkWeight(v); !checked)
            return plainError(name + " values " + checked.error().message);
    } else if (name == "r_min") {
        if (!v.isDouble() || !(v.toDouble() >= 0 && v.toDouble() <= 1))
            return plainError("r_min values must be numbers in [0, 1]");
    } else if (name == "vmax") {
        if (!v.isDouble() || !(v.toDouble() > 0 && v.toDouble() <= 1))
            return plainError("vmax values must be numbers in (0, 1] (a fraction of each parameter's range)");
    } else if (name == "failures") {
        if (!v.isString())
            return plainError("failures values must be strings: none, all:K, random:K:N or worst:K:N");
        const std::string s = v.toString().toStdString();
        if (s.rfind("scenarios:", 0) == 0)
            return plainError("failures \"scenarios:FILE\" is not supported in specs; use none, all:K, random:K:N or worst:K:N");
        if (const auto t = FailureTraining::parse(s, 1000); !t)
            return plainError("bad failures value \"" + s + "\": " + t.error().message);
    } else if (name == "aggregate") {
        if (!v.isString() || !aggregateFromName(v.toString().toStdString()))
            return plainError("aggregate values must be \"sum\", \"mean\" or \"min\"");
    } else if (name == "starts") {
        if (!v.isString() || (v.toString() != QLatin1String("random") && v.toString() != QLatin1String("structured")))
            return plainError("starts values must be \"random\" or \"structured\"");
    } else if (name == "sharing") {
        if (!v.isString() || (v.toString() != QLatin1String("none") && v.toString() != QLatin1String("mirror")))
            return plainError("sharing values must be \"none\" or \"mirror\"");
    } else if (name == "task") {
        if (!v.isString() || !taskFromName(v.toString().toStdString()))
            return plainError("task values must be \"forward\", \"backward\", \"rotate-left\" or \"rotate-right\"");
    }
    return success();
}

// Methods a setting applies to; empty: every method.
std::vector<std::string> methodsOf(const std::string &setting)
{
    if (setting == "r_min")
        return {"fe-pso", "fe-ga"};
    if (setting == "vmax")
        return {"pso", "fe-pso"};
    if (setting == "starts")
        return {"cmaes"};
    return {};
}

std::optional<std::vector<std::string>> stringList(const QJsonValue &v)
{
    if (!v.isArray() || v.toArray().isEmpty())
        return std::nullopt;
    std::vector<std::string> out;
    for (const QJsonValue &item : v.toArray()) {
        if (!item.isString() || item.toString().isEmpty())
            return std::nullopt;
        out.push_back(item.toString().toStdString());
    }
    return out;
}

// The spec's identity: name, kind, description, base seed and repeats.
Result<void> readIdentity(const QJsonObject &o, const SpecReader &reader, ExperimentSpec &spec)
{
    spec.name = o.value(QStringLiteral("name")).toString().toStdString();
    if (!o.value(QStringLiteral("name")).isString() || spec.name.empty())
        return reader.at(QStringLiteral("name"), "\"name\" must be a non-empty string");
    spec.description = o.value(QStringLiteral("description")).toString().toStdString();
    const QString kind = o.value(QStringLiteral("kind")).toString();
    if (kind == QLatin1String("sweep"))
        spec.kind = ExperimentSpec::Kind::Sweep;
    else if (kind == QLatin1String("comparison"))
        spec.kind = ExperimentSpec::Kind::Comparison;
    else if (kind == QLatin1String("failures"))
        spec.kind = ExperimentSpec::Kind::Failures;
    else
        return reader.at(QStringLiteral("kind"), "\"kind\" must be \"sweep\", \"comparison\" or \"failures\"");

    if (o.contains(QStringLiteral("base_seed"))) {
        const QJsonValue v = o.value(QStringLiteral("base_seed"));
        const double d = v.toDouble(-1);
        if (!v.isDouble() || d < 0 || d > 9007199254740991.0 || d != std::floor(d))
            return reader.at(QStringLiteral("base_seed"), "\"base_seed\" must be an integer in [0, 2^53)");
        spec.baseSeed = static_cast<std::uint64_t>(d);
    }
    if (o.contains(QStringLiteral("repeats"))) {
        const double d = o.value(QStringLiteral("repeats")).toDouble(-1);
        if (!(d >= 1 && d <= 10000 && d == std::floor(d)))
            return reader.at(QStringLiteral("repeats"), "\"repeats\" must be an integer in [1, 10000]");
        spec.repeats = static_cast<int>(d);
    }
    return success();
}

// What the study crosses: robots, CPG kinds and methods.
Result<void> readLists(const QJsonObject &o, const SpecReader &reader, ExperimentSpec &spec)
{
    const auto robots = stringList(o.value(QStringLiteral("robots")));
    if (!robots)
        return reader.at(QStringLiteral("robots"), "\"robots\" must be a non-empty list of robot files or names");
    spec.robots = *robots;
    const auto cpgs = stringList(o.value(QStringLiteral("cpgs")));
    if (!cpgs)
        return reader.at(QStringLiteral("cpgs"), "\"cpgs\" must be a non-empty list of CPG kinds");
    for (const std::string &c : *cpgs) {
        if (!cpgKindFromName(c))
            return reader.at(QStringLiteral("cpgs"), "unknown CPG kind \"" + c + "\"; use " + cpgKindChoices());
    }
    spec.cpgs = *cpgs;
    const auto methods = stringList(o.value(QStringLiteral("methods")));
    if (!methods)
        return reader.at(QStringLiteral("methods"), "\"methods\" must be a non-empty list of methods");
    for (const std::string &m : *methods) {
        if (!isMethod(m))
            return reader.at(QStringLiteral("methods"),
                        "unknown method \"" + m + "\"; use pso, fe-pso, ga, fe-ga, cmaes or hybrid");
    }
    spec.methods = *methods;
    for (const auto *list : {&spec.robots, &spec.cpgs, &spec.methods}) {
        if (std::set<std::string>(list->begin(), list->end()).size() != list->size())
            return reader.at({}, "a robot, CPG kind or method is listed twice");
    }
    return success();
}

// Each run's budget, gait length and threads.
Result<void> readBudget(const QJsonObject &o, const SpecReader &reader, ExperimentSpec &spec)
{
    const QJsonValue budget = o.value(QStringLiteral("budget"));
    const QJsonObject b = budget.toObject();
    if (!budget.isObject() || b.size() != 1
        || !(b.contains(QStringLiteral("iterations")) || b.contains(QStringLiteral("evaluations"))))
        return reader.at(QStringLiteral("budget"), "\"budget\" must be {\"iterations\": N} or {\"evaluations\": N}");
    const double n = b.begin().value().toDouble(-1);
    if (!(n >= 1 && n <= 1e9 && n == std::floor(n)))
        return reader.at(QStringLiteral("budget"), "the budget must be a positive integer");
    if (b.contains(QStringLiteral("iterations")))
        spec.iterations = static_cast<int>(std::min(n, 1e6));
    else
        spec.evaluations = static_cast<long long>(n);

    if (o.contains(QStringLiteral("seconds"))) {
        spec.seconds = o.value(QStringLiteral("seconds")).toDouble(-1);
        if (!(spec.seconds > 0 && spec.seconds <= 600))
            return reader.at(QStringLiteral("seconds"), "\"seconds\" must be a number in (0, 600]");
    }
    if (o.contains(QStringLiteral("threads"))) {
        const double t = o.value(QStringLiteral("threads")).toDouble(-1);
        if (!(t >= 0 && t <= 256 && t == std::floor(t)))
            return reader.at(QStringLiteral("threads"), "\"threads\" must be an integer in [0, 256] (0: all cores)");
        spec.threads = static_cast<int>(t);
    }
    return success();
}

// The physics and Eq. 4.1's weights every run uses unless a setting sweeps them.
Result<void> readPhysics(const QJsonObject &o, const SpecReader &reader, ExperimentSpec &spec)
{
    if (o.contains(QStringLiteral("sim"))) {
        const QJsonValue sv = o.value(QStringLiteral("sim"));
        if (!sv.isObject())
            return reader.at(QStringLiteral("sim"), "\"sim\" must be an object of physics settings, as gaits record them");
        const QJsonObject so = sv.toObject();
        for (auto it = so.begin(); it != so.end(); ++it) {
            if (it.key() == QLatin1String("solver")) {
                const QString solver = it.value().toString();
                if (solver != QLatin1String("step") && solver != QLatin1String("quickstep"))
                    return reader.at(it.key(), "sim.solver must be \"step\" or \"quickstep\"");
                spec.sim.solver = solver == QLatin1String("step") ? StepSolver::Step : StepSolver::QuickStep;
                continue;
            }
            const SimConfigField *field = simConfigField(it.key().toStdString());
            if (!field)
                return reader.at(it.key(), "\"" + it.key().toStdString() + "\" is not a physics setting");
            if (!it.value().isDouble())
                return reader.at(it.key(), "sim." + it.key().toStdString() + " must be a number");
            if (auto checked = checkFieldValue(*field, it.value().toDouble()); !checked)
                return reader.at(it.key(), "sim." + it.key().toStdString() + " " + checked.error().message);
            setFieldValue(spec.sim, *field, it.value().toDouble());
        }
        if (auto valid = validateSimConfig(spec.sim); !valid)
            return reader.at(QStringLiteral("sim"), "sim: " + valid.error().message);
    }
    if (o.contains(QStringLiteral("sim_ranges"))) {
        const QJsonValue rv = o.value(QStringLiteral("sim_ranges"));
        if (!rv.isObject())
            return reader.at(QStringLiteral("sim_ranges"),
                             "\"sim_ranges\" must be an object like {\"friction\": [0.5, 1.2], \"samples\": 4}");
        auto ranges = PhysicsRanges::fromJson(rv.toObject());
        if (!ranges)
            return reader.at(QStringLiteral("sim_ranges"), "sim_ranges: " + ranges.error().message);
        spec.simRanges = *ranges;
    }
    if (o.contains(QStringLiteral("weights"))) {
        const QJsonValue wv = o.value(QStringLiteral("weights"));
        const QJsonObject wo = wv.toObject();
        if (!wv.isObject() || wo.isEmpty())
            return reader.at(QStringLiteral("weights"), "\"weights\" must be {\"a\": A, \"b\": B}");
        for (auto it = wo.begin(); it != wo.end(); ++it) {
            if (it.key() != QLatin1String("a") && it.key() != QLatin1String("b"))
                return reader.at(QStringLiteral("weights"), "\"weights\" has only \"a\" and \"b\", not \""
                                                           + it.key().toStdString() + "\"");
            if (const auto checked = checkWeight(it.value()); !checked)
                return reader.at(QStringLiteral("weights"), "weights." + it.key().toStdString() + " " + checked.error().message);
        }
        spec.weights.a = wo.value(QStringLiteral("a")).toDouble(spec.weights.a);
        spec.weights.b = wo.value(QStringLiteral("b")).toDouble(spec.weights.b);
    }
    return success();
}

// The swept settings, in the order the file lists them.
Result<void> readSettings(const QJsonObject &o, const QByteArray &bytes, const SpecReader &reader,
                          ExperimentSpec &spec)
{
    if (o.contains(QStringLiteral("settings"))) {
        const QJsonValue sv = o.value(QStringLiteral("settings"));
        if (!sv.isObject())
            return reader.at(QStringLiteral("settings"), "\"settings\" must be an object of setting name: [values...]");
        // Qt sorts object keys; keep the order the file lists them in.
        std::vector<std::pair<qsizetype, QString>> order;
        const QJsonObject so = sv.toObject();
        const QString text = QString::fromUtf8(bytes);
        const qsizetype from = std::max<qsizetype>(0, text.indexOf(QStringLiteral("\"settings\"")));
        for (auto it = so.begin(); it != so.end(); ++it)
            order.emplace_back(text.indexOf(QLatin1Char('"') + it.key() + QLatin1Char('"'), from), it.key());
        std::sort(order.begin(), order.end());
        for (const auto &[pos, key] : order) {
            if (!isKnownSetting(key))
                return reader.at(key, "unknown setting \"" + key.toStdString()
                                     + "\"; a spec may sweep r_min, vmax, failures, aggregate, task, "
                                       "sim.<physics key> (e.g. sim.friction) and weights.a, weights.b");
            const QJsonValue values = so.value(key);
            if (!values.isArray() || values.toArray().isEmpty())
                return reader.at(key, "setting \"" + key.toStdString() + "\" must be a non-empty list of values");
            SettingAxis axis{key.toStdString(), {}};
            for (const QJsonValue &v : values.toArray()) {
                if (const auto checked = checkSettingValue(axis.name, v); !checked)
                    return reader.at(key, checked.error().message);
                SettingValue value{v, settingText(v)};
                if (std::find(axis.values.begin(), axis.values.end(), value) != axis.values.end())
                    return reader.at(key, "setting \"" + axis.name + "\" lists the value " + value.text + " twice");
                axis.values.push_back(value);
            }
            if (const auto applies = methodsOf(axis.name); !applies.empty()) {
                for (const std::string &m : spec.methods) {
                    if (std::find(applies.begin(), applies.end(), m) == applies.end())
                        return reader.at(key, "setting \"" + axis.name + "\" applies to " + applies[0]
                                             + (applies.size() > 1 ? " and " + applies[1] : std::string())
                                             + " only, but the spec also lists method " + m);
                }
            }
            spec.settings.push_back(std::move(axis));
        }
    }
    return success();
}

// The baseline of a sweep, the failure study's largest scenario, the targets.
Result<void> readAnalysisKeys(const QJsonObject &o, const SpecReader &reader, ExperimentSpec &spec)
{
    if (o.contains(QStringLiteral("baseline"))) {
        const QJsonValue bv = o.value(QStringLiteral("baseline"));
        if (!bv.isObject())
            return reader.at(QStringLiteral("baseline"), "\"baseline\" must be an object of setting name: value");
        const QJsonObject bo = bv.toObject();
        for (auto it = bo.begin(); it != bo.end(); ++it) {
            const auto axis = std::find_if(spec.settings.begin(), spec.settings.end(),
                                           [&](const SettingAxis &a) { return it.key().toStdString() == a.name; });
            if (axis == spec.settings.end())
                return reader.at(QStringLiteral("baseline"),
                            "baseline setting \"" + it.key().toStdString() + "\" is not one of the swept settings");
            const SettingValue value{it.value(), settingText(it.value())};
            if (std::find(axis->values.begin(), axis->values.end(), value) == axis->values.end())
                return reader.at(QStringLiteral("baseline"), "baseline value " + value.text + " of \"" + axis->name
                                                            + "\" is not among its swept values");
            spec.baseline.emplace_back(axis->name, value);
        }
    }

    if (o.contains(QStringLiteral("max_failed"))) {
        const double k = o.value(QStringLiteral("max_failed")).toDouble(-1);
        if (!(k >= 0 && k <= 10 && k == std::floor(k)))
            return reader.at(QStringLiteral("max_failed"), "\"max_failed\" must be an integer in [0, 10]");
        spec.maxFailed = static_cast<int>(k);
    } else if (spec.kind == ExperimentSpec::Kind::Failures) {
        spec.maxFailed = 1;
        for (const SettingAxis &a : spec.settings) {
            if (a.name != "failures")
                continue;
            for (const SettingValue &v : a.values) {
                if (const auto t = FailureTraining::parse(v.text, 1000); t && t->mode != FailureTraining::Mode::None)
                    spec.maxFailed = std::max(spec.maxFailed, t->maxFailed);
            }
        }
    }

    if (o.contains(QStringLiteral("targets"))) {
        const QJsonValue tv = o.value(QStringLiteral("targets"));
        if (!tv.isArray())
            return reader.at(QStringLiteral("targets"), "\"targets\" must be a list of fitness values");
        for (const QJsonValue &t : tv.toArray()) {
            if (!t.isDouble())
                return reader.at(QStringLiteral("targets"), "\"targets\" must be a list of fitness values");
            spec.targets.push_back(t.toDouble());
        }
    }
    return success();
}

} // namespace

std::string_view experimentKindName(ExperimentSpec::Kind kind)
{
    switch (kind) {
    case ExperimentSpec::Kind::Sweep: return "sweep";
    case ExperimentSpec::Kind::Comparison: return "comparison";
    case ExperimentSpec::Kind::Failures: return "failures";
    }
    return "comparison";
}

std::string settingText(const QJsonValue &value)
{
    if (value.isDouble())
        return QString::number(value.toDouble(), 'g', QLocale::FloatingPointShortest).toStdString();
    if (value.isBool())
        return value.toBool() ? "true" : "false";
    return value.toString().toStdString();
}

Result<ExperimentSpec> parseExperimentSpec(const QByteArray &bytes, const std::string &file)
{
    const SpecReader reader(bytes, file);
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumnAt(bytes, parseError.offset);
        return Error{file, line, column, "malformed JSON: " + parseError.errorString().toStdString()};
    }
    if (!doc.isObject())
        return Error{file, 1, 1, "a spec is a JSON object"};
    const QJsonObject o = doc.object();
    auto fail = [&](const QString &key, const std::string &message) { return reader.at(key, message); };
    static const std::initializer_list<const char *> known{
        "name", "kind", "description", "base_seed", "repeats", "robots", "cpgs", "methods", "budget", "seconds",
        "threads", "settings", "baseline", "max_failed", "targets", "report", "sim", "sim_ranges", "weights"};
    for (auto it = o.begin(); it != o.end(); ++it) {
        if (std::none_of(known.begin(), known.end(), [&](const char *k) { return it.key() == QLatin1String(k); }))
            return fail(it.key(), "unknown key \"" + it.key().toStdString() + "\"; a spec has " + keyList(known));
    }
    if (o.contains(QStringLiteral("report")) && !o.value(QStringLiteral("report")).isObject())
        return fail(QStringLiteral("report"), "\"report\" (options of the report step) must be an object");
    for (const char *required : {"name", "kind", "robots", "cpgs", "methods", "budget"}) {
        if (!o.contains(QLatin1String(required)))
            return fail({}, std::string("missing key \"") + required + "\"");
    }

    ExperimentSpec spec;
    spec.json = o;
    // The parts in order; a later one relies on what earlier ones read.
    Result<void> read = readIdentity(o, reader, spec);
    if (read)
        read = readLists(o, reader, spec);
    if (read)
        read = readBudget(o, reader, spec);
    if (read)
        read = readPhysics(o, reader, spec);
    if (read)
        read = readSettings(o, bytes, reader, spec);
    if (read)
        read = readAnalysisKeys(o, reader, spec);
    if (!read)
        return read.error();
    return spec;
}

} // namespace loco
