// SPDX-License-Identifier: GPL-3.0-or-later
#include "gait.h"
#include "textposition.h"

#include "cpg/cpg.h"
#include "organism/gridlimits.h"
#include "simconfigjson.h"
#include "atomicfile.h"
#include "boundedfile.h"
#include "qtstring.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <charconv>
#include <cmath>

namespace loco {

Gait gaitFor(const Organism &organism, CpgKind kind, std::vector<double> parameters)
{
    Gait gait;
    gait.kind = kind;
    gait.parameters = std::move(parameters);
    gait.organismName = organism.name();
    gait.organismHash = organism.contentHash();
    gait.moduleCount = organism.moduleCount();
    gait.provenance.tool = std::string("loco ") + LOCO_VERSION;
    return gait;
}

std::optional<std::string> fitnessUnitNote(const Gait &gait, const std::string &fileName)
{
    if (gait.fitnessUnit == FitnessUnit::ModuleLengths)
        return std::nullopt;
    std::string note = fileName + ": a format 1 gait; its recorded fitness";
    if (gait.fitness)
        note += " " + std::to_string(*gait.fitness);
    return note + " counts distance in metres, not in module lengths as this version does; simulate it to "
                  "score it again";
}

std::optional<long long> trueEvaluationsOf(const Gait &gait)
{
    if (gait.provenance.trueEvaluations)
        return gait.provenance.trueEvaluations;
    // Runs wrote the count only into their settings text before it had a key.
    static constexpr std::string_view kKey = "true_evaluations=";
    const std::string &text = gait.provenance.settings;
    for (std::size_t at = text.find(kKey); at != std::string::npos; at = text.find(kKey, at + 1)) {
        if (at > 0 && text[at - 1] != ' ')
            continue;
        const char *first = text.data() + at + kKey.size();
        long long count = 0;
        const auto [end, ec] = std::from_chars(first, text.data() + text.size(), count);
        if (ec == std::errc() && end != first && (end == text.data() + text.size() || *end == ' ') && count >= 0)
            return count;
    }
    return std::nullopt;
}

std::string gaitToJson(const Gait &gait)
{
    QJsonObject parameters;
    const auto specs = cpgParameterSpecs(gait.kind, gait.moduleCount);
    for (std::size_t i = 0; i < specs.size() && i < gait.parameters.size(); ++i)
        parameters.insert(qs(specs[i].name), gait.parameters[i]);

    QJsonObject provenance{{QStringLiteral("tool"), qs(gait.provenance.tool)},
                           {QStringLiteral("method"), qs(gait.provenance.method)}};
    if (gait.provenance.seed)
        provenance.insert(QStringLiteral("seed"), QString::number(*gait.provenance.seed));
    if (!gait.provenance.settings.empty())
        provenance.insert(QStringLiteral("settings"), qs(gait.provenance.settings));
    if (gait.provenance.trueEvaluations)
        provenance.insert(QStringLiteral("true_evaluations"), static_cast<double>(*gait.provenance.trueEvaluations));

    QJsonObject root{
        {QStringLiteral("format"), QStringLiteral("locostudio-gait")},
        {QStringLiteral("version"), Gait::kFormatVersion},
        {QStringLiteral("organism"),
         QJsonObject{{QStringLiteral("name"), qs(gait.organismName)},
                     {QStringLiteral("hash"), qs(gait.organismHash)},
                     {QStringLiteral("modules"), gait.moduleCount}}},
        {QStringLiteral("cpg"),
         QJsonObject{{QStringLiteral("kind"), qs(cpgKindName(gait.kind))},
                     {QStringLiteral("parameters"), parameters}}},
        {QStringLiteral("task"), qs(taskName(gait.task))},
        {QStringLiteral("weights"),
         QJsonObject{{QStringLiteral("a"), gait.weights.a}, {QStringLiteral("b"), gait.weights.b}}},
        {QStringLiteral("duration"), gait.duration},
        {QStringLiteral("sim_config"), simConfigToJson(gait.config)},
        {QStringLiteral("failures"), qs(gait.failures.toString())},
        {QStringLiteral("fitness"), gait.fitness ? QJsonValue(*gait.fitness) : QJsonValue()},
        {QStringLiteral("fitness_unit"), gait.fitnessUnit == FitnessUnit::Metres ? QStringLiteral("metres")
                                                                                 : QStringLiteral("module-lengths")},
        {QStringLiteral("provenance"), provenance},
    };
    if (gait.training) {
        QJsonArray scenarios;
        for (const FailureScenario &scenario : gait.training->scenarios)
            scenarios.append(qs(scenario.toString()));
        root.insert(QStringLiteral("training"), QJsonObject{{QStringLiteral("failures"), qs(gait.training->failures)},
                                                            {QStringLiteral("aggregate"), qs(gait.training->aggregate)},
                                                            {QStringLiteral("scenarios"), scenarios}});
    }
    if (gait.simRanges) {
        QJsonObject ranges = gait.simRanges->toJson();
        ranges.insert(QStringLiteral("drawn"), drawnPhysicsToJson(*gait.simRanges, gait.drawnPhysics));
        root.insert(QStringLiteral("sim_ranges"), ranges);
    }
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

Result<Gait> gaitFromJson(std::string_view json, const std::string &fileName)
{
    auto fail = [&](std::string message, int line = 0, int column = 0) {
        return Error{fileName, line, column, std::move(message)};
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(
        QByteArray(json.data(), static_cast<qsizetype>(json.size())), &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumnAt(json, parseError.offset);
        return fail("malformed JSON: " + parseError.errorString().toStdString(), line, column);
    }
    if (!doc.isObject())
        return fail("expected a JSON object (a LocoStudio gait)", 1, 1);
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String("locostudio-gait"))
        return fail("not a LocoStudio gait: \"format\" must be \"locostudio-gait\"");
    const int version = root.value(QStringLiteral("version")).toInt(-1);
    if (version < 1 || version > Gait::kFormatVersion)
        return fail("unsupported gait format version " + std::to_string(version) + " (this version reads 1 to "
                    + std::to_string(Gait::kFormatVersion) + ")");

    Gait gait;
    // Format 1 counted Eq. 4.1's distance in metres and had no unit key.
    gait.fitnessUnit = version == 1 ? FitnessUnit::Metres : FitnessUnit::ModuleLengths;
    const QString unit = root.value(QStringLiteral("fitness_unit")).toString();
    if (version >= 2 && unit != QLatin1String("module-lengths") && unit != QLatin1String("metres"))
        return fail("fitness_unit must be \"module-lengths\" or \"metres\"");
    if (unit == QLatin1String("metres"))
        gait.fitnessUnit = FitnessUnit::Metres;
    const QJsonObject organism = root.value(QStringLiteral("organism")).toObject();
    gait.organismName = organism.value(QStringLiteral("name")).toString().toStdString();
    gait.organismHash = organism.value(QStringLiteral("hash")).toString().toStdString();
    gait.moduleCount = organism.value(QStringLiteral("modules")).toInt(0);
    if (gait.organismHash.size() != 64 || gait.moduleCount < 1)
        return fail("\"organism\" needs \"name\", a 64-digit \"hash\" and \"modules\" >= 1");
    // No robot has more modules than a grid may hold; a larger count would
    // only ask for (fb-nonlinear: m² + 2m) parameters no file can carry.
    if (gait.moduleCount > grid::kMaxModules)
        return fail("\"organism\".\"modules\" is " + std::to_string(gait.moduleCount) + "; a robot has at most "
                    + std::to_string(grid::kMaxModules) + " modules");

    const QJsonObject cpg = root.value(QStringLiteral("cpg")).toObject();
    const auto kind = cpgKindFromName(cpg.value(QStringLiteral("kind")).toString().toStdString());
    if (!kind)
        return fail("cpg.kind must be " + cpgKindChoices());
    gait.kind = *kind;
    const QJsonObject params = cpg.value(QStringLiteral("parameters")).toObject();
    for (const ParameterSpec &spec : cpgParameterSpecs(gait.kind, gait.moduleCount)) {
        const QJsonValue v = params.value(qs(spec.name));
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail("cpg.parameters." + spec.name + " is missing or not a number");
        gait.parameters.push_back(v.toDouble());
    }
    if (static_cast<std::size_t>(params.size()) != gait.parameters.size())
        return fail("cpg.parameters has " + std::to_string(params.size()) + " entries; a "
                    + std::string(cpgKindName(gait.kind)) + " CPG for " + std::to_string(gait.moduleCount)
                    + " modules has " + std::to_string(gait.parameters.size()));

    const auto task = taskFromName(root.value(QStringLiteral("task")).toString(QStringLiteral("forward")).toStdString());
    if (!task)
        return fail("task must be forward, backward, rotate-left or rotate-right");
    gait.task = *task;
    const QJsonObject weights = root.value(QStringLiteral("weights")).toObject();
    gait.weights.a = weights.value(QStringLiteral("a")).toDouble(gait.weights.a);
    gait.weights.b = weights.value(QStringLiteral("b")).toDouble(gait.weights.b);
    gait.duration = root.value(QStringLiteral("duration")).toDouble(gait.duration);
    if (!(gait.duration > 0 && gait.duration <= 3600))
        return fail("duration must be in (0, 3600] s");

    const auto config = simConfigFromJson(root.value(QStringLiteral("sim_config")).toObject());
    if (!config)
        return fail(config.error().message);
    gait.config = *config;

    const auto failures = FailureScenario::parse(root.value(QStringLiteral("failures")).toString().toStdString(),
                                                 gait.moduleCount);
    if (!failures)
        return fail("failures: " + failures.error().message);
    gait.failures = *failures;

    const QJsonValue fitness = root.value(QStringLiteral("fitness"));
    if (fitness.isDouble())
        gait.fitness = fitness.toDouble();
    const QJsonObject provenance = root.value(QStringLiteral("provenance")).toObject();
    gait.provenance.tool = provenance.value(QStringLiteral("tool")).toString().toStdString();
    gait.provenance.method = provenance.value(QStringLiteral("method")).toString().toStdString();
    gait.provenance.settings = provenance.value(QStringLiteral("settings")).toString().toStdString();
    bool seedOk = false;
    const qulonglong seed = provenance.value(QStringLiteral("seed")).toString().toULongLong(&seedOk);
    if (seedOk)
        gait.provenance.seed = seed;
    if (provenance.contains(QStringLiteral("true_evaluations"))) {
        const double count = provenance.value(QStringLiteral("true_evaluations")).toDouble(-1);
        if (!(count >= 0 && count <= 9007199254740992.0) || count != std::floor(count))
            return fail("provenance.true_evaluations must be a whole number >= 0");
        gait.provenance.trueEvaluations = static_cast<long long>(count);
    }

    if (root.contains(QStringLiteral("training"))) {
        const QJsonObject training = root.value(QStringLiteral("training")).toObject();
        TrainingRecord record;
        record.failures = training.value(QStringLiteral("failures")).toString().toStdString();
        record.aggregate = training.value(QStringLiteral("aggregate")).toString(QStringLiteral("sum")).toStdString();
        if (record.aggregate != "sum" && record.aggregate != "mean" && record.aggregate != "min")
            return fail("training.aggregate must be sum, mean or min");
        const QJsonArray scenarios = training.value(QStringLiteral("scenarios")).toArray();
        for (qsizetype i = 0; i < scenarios.size(); ++i) {
            const auto scenario = FailureScenario::parse(scenarios.at(i).toString().toStdString(), gait.moduleCount);
            if (!scenarios.at(i).isString() || !scenario)
                return fail("training.scenarios[" + std::to_string(i) + "]: "
                            + (scenarios.at(i).isString() ? scenario.error().message
                                                          : std::string("expected a scenario string")));
            record.scenarios.push_back(*scenario);
        }
        if (record.scenarios.empty())
            return fail("training.scenarios must list the scenarios the gait was trained on");
        gait.training = std::move(record);
    }
    if (root.contains(QStringLiteral("sim_ranges"))) {
        QJsonObject object = root.value(QStringLiteral("sim_ranges")).toObject();
        const QJsonArray drawn = object.take(QStringLiteral("drawn")).toArray();
        auto ranges = PhysicsRanges::fromJson(object);
        if (!ranges)
            return fail("sim_ranges: " + ranges.error().message);
        auto physics = drawnPhysicsFromJson(*ranges, drawn, gait.config);
        if (!physics)
            return fail("sim_ranges: " + physics.error().message);
        gait.simRanges = std::move(*ranges);
        gait.drawnPhysics = std::move(*physics);
    }
    return gait;
}

Result<Gait> loadGaitFile(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kGait);
    if (!bytes)
        return bytes.error();
    return gaitFromJson(std::string_view(bytes->constData(), static_cast<std::size_t>(bytes->size())), path);
}

Result<void> saveGaitFile(const Gait &gait, const std::string &path)
{
    return writeFileAtomically(QString::fromStdString(path), QByteArray::fromStdString(gaitToJson(gait)));
}

bool gaitFitsOrganism(const Gait &gait, const Organism &organism)
{
    return !gait.organismHash.empty() && gait.organismHash == organism.contentHash()
           && gait.parameters.size() == cpgParameterCount(gait.kind, organism.moduleCount());
}

Result<void> checkGaitMatches(const Gait &gait, const Organism &organism, const std::string &gaitFile)
{
    if (gaitFitsOrganism(gait, organism))
        return success();
    if (gait.organismHash.empty())
        return Error{gaitFile, 0, 0, "this gait does not say which robot it was made for (no organism hash)"};
    if (gait.organismHash == organism.contentHash())
        return Error{gaitFile, 0, 0,
                     "this gait has " + std::to_string(gait.parameters.size()) + " parameters; a "
                         + std::string(cpgKindName(gait.kind)) + " CPG for '" + organism.name() + "' ("
                         + std::to_string(organism.moduleCount()) + " modules) has "
                         + std::to_string(cpgParameterCount(gait.kind, organism.moduleCount()))};
    return Error{gaitFile, 0, 0,
                 "this gait was made for robot '" + gait.organismName + "' (" + std::to_string(gait.moduleCount)
                     + " modules, hash " + gait.organismHash.substr(0, 12) + "), not for '" + organism.name()
                     + "' (" + std::to_string(organism.moduleCount()) + " modules, hash "
                     + organism.contentHash().substr(0, 12) + ")"};
}

} // namespace loco
