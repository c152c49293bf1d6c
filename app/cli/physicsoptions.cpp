// SPDX-License-Identifier: GPL-3.0-or-later
#include "physicsoptions.h"

#include "boundedfile.h"
#include "clisupport.h"
#include "gait/simconfigjson.h"

#include <QJsonDocument>
#include <QJsonParseError>

namespace loco::cli {

namespace {

// Single options for the physics a user changes most, and the SimConfig
// key each sets.
struct PhysicsOption
{
    const char *option;
    const char *key;
    const char *help;
};

constexpr PhysicsOption kPhysics[] = {
    {"friction", "friction", "Coulomb friction coefficient, module-ground and module-module (default 1)."},
    {"torque", "torque_limit", "Motor torque limit in N·m (default 16)."},
    {"gain", "gain", "Motor gain in 1/s: velocity = gain × angle error (default 5)."},
    {"dt", "dt", "Physics step in seconds (default 0.01)."},
};

} // namespace

QList<QCommandLineOption> physicsOptions()
{
    QList<QCommandLineOption> options;
    for (const PhysicsOption &p : kPhysics)
        options.append({QLatin1String(p.option), QString::fromUtf8(p.help), QStringLiteral("X")});
    options.append({QStringLiteral("solver"),
                    QStringLiteral("ODE stepper: step (exact, the default) or quickstep (opt-in, 2-5x faster on "
                                   "contact-rich robots, less accurate: docs/performance.md)."),
                    QStringLiteral("NAME")});
    options.append({QStringLiteral("weights"), QStringLiteral("Fitness weights A,B of Eq. 4.1 (default 1,2)."),
                    QStringLiteral("A,B")});
    options.append({QStringLiteral("sim-config"),
                    QStringLiteral("Physics from a JSON file with the keys a gait's sim_config records."),
                    QStringLiteral("FILE")});
    options.append({QStringLiteral("physics-ranges"),
                    QStringLiteral("Train or score across physics: k physics drawn from the [low, high] ranges of a\n"
                                   "JSON file around the other physics options (docs/physics-ranges.md)."),
                    QStringLiteral("FILE")});
    return options;
}

QString optionForKey(const std::string &key)
{
    for (const PhysicsOption &p : kPhysics) {
        if (key == std::string("sim.") + p.key)
            return QStringLiteral("--") + QLatin1String(p.option);
    }
    if (key == "weights")
        return QStringLiteral("--weights");
    if (key == "sim.solver")
        return QStringLiteral("--solver");
    if (key.starts_with("sim_ranges"))
        return QStringLiteral("--physics-ranges");
    if (key.starts_with("sim"))
        return QStringLiteral("--sim-config ") + QString::fromStdString(key.size() > 4 ? key.substr(4) : key);
    if (key == "r_min")
        return QStringLiteral("--r-min");
    if (key == "cpg" || key == "method" || key == "task" || key == "iterations" || key == "evaluations"
        || key == "minutes" || key == "seconds" || key == "seed" || key == "threads" || key == "vmax"
        || key == "failures" || key == "aggregate" || key == "starts" || key == "sharing" || key == "population"
        || key == "c1" || key == "c2" || key == "inertia" || key == "sigma0")
        return QStringLiteral("--") + QString::fromStdString(key);
    if (key == "mutation_rate" || key == "keep_fraction")
        return QStringLiteral("--") + QString::fromStdString(key).replace(QLatin1Char('_'), QLatin1Char('-'));
    return QString::fromStdString(key);
}

bool loadSimConfigOption(const QString &path, SimConfig &config)
{
    const Result<QByteArray> read = readBoundedFile(path, files::kSimConfig);
    if (!read) {
        printError(read.error());
        return false;
    }
    const QByteArray &bytes = *read;
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject()) {
        const QByteArray before = bytes.left(parseError.offset);
        const int line = int(before.count('\n')) + 1;
        const int column = int(parseError.offset - (before.lastIndexOf('\n') + 1)) + 1;
        printError(Error{path.toStdString(), line, column,
                         doc.isObject() || parseError.error != QJsonParseError::NoError
                             ? "malformed JSON: " + parseError.errorString().toStdString()
                             : "expected a JSON object of physics settings"});
        return false;
    }
    // Start from the config given so that a file with a few keys changes only those.
    QJsonObject merged = simConfigToJson(config);
    const QJsonObject given = doc.object();
    for (auto it = given.begin(); it != given.end(); ++it) {
        // What `loco calibrate` says of how it found the values (docs/calibration.md).
        if (it.key() == QLatin1String("calibration"))
            continue;
        if (!simConfigField(it.key().toStdString()) && it.key() != QLatin1String("solver")) {
            printError(Error{path.toStdString(), 0, 0, "\"" + it.key().toStdString() + "\" is not a physics setting"});
            return false;
        }
        merged.insert(it.key(), it.value());
    }
    const auto parsed = simConfigFromJson(merged);
    if (!parsed) {
        printError(Error{path.toStdString(), 0, 0, parsed.error().message});
        return false;
    }
    config = *parsed;
    return true;
}

bool applyPhysicsOptions(const QCommandLineParser &parser, const QString &verb, SimConfig &config,
                         FitnessWeights &weights)
{
    if (parser.isSet(QStringLiteral("sim-config")) && !loadSimConfigOption(parser.value(QStringLiteral("sim-config")), config))
        return false;
    bool bad = false;
    for (const PhysicsOption &p : kPhysics) {
        const auto value = numberOption(parser, QLatin1String(p.option), verb, bad);
        if (!value)
            continue;
        const SimConfigField *field = simConfigField(p.key);
        if (auto checked = checkFieldValue(*field, *value); !checked) {
            printUsageError(verb, QStringLiteral("--%1 %2").arg(QLatin1String(p.option),
                                                                 QString::fromStdString(checked.error().message)));
            return false;
        }
        setFieldValue(config, *field, *value);
    }
    if (bad)
        return false;
    if (parser.isSet(QStringLiteral("solver"))) {
        const QString name = parser.value(QStringLiteral("solver"));
        if (name == QLatin1String("step"))
            config.solver = StepSolver::Step;
        else if (name == QLatin1String("quickstep"))
            config.solver = StepSolver::QuickStep;
        else {
            printUsageError(verb, QStringLiteral("--solver must be step or quickstep, not \"%1\"").arg(name));
            return false;
        }
    }
    if (parser.isSet(QStringLiteral("weights"))) {
        const QStringList parts = parser.value(QStringLiteral("weights")).split(QLatin1Char(','));
        bool okA = false, okB = false;
        const double a = parts.size() == 2 ? parts[0].trimmed().toDouble(&okA) : 0;
        const double b = parts.size() == 2 ? parts[1].trimmed().toDouble(&okB) : 0;
        if (!okA || !okB || !(a >= 0 && a <= 1000 && b >= 0 && b <= 1000)) {
            printUsageError(verb, QStringLiteral("--weights must be A,B with both in [0, 1000], e.g. 1,2"));
            return false;
        }
        weights = {a, b};
    }
    if (auto valid = validateSimConfig(config); !valid) {
        printUsageError(verb, QString::fromStdString(valid.error().message));
        return false;
    }
    return true;
}

bool applyPhysicsRangesOption(const QCommandLineParser &parser, std::optional<PhysicsRanges> &ranges)
{
    if (!parser.isSet(QStringLiteral("physics-ranges")))
        return true;
    auto loaded = loadPhysicsRangesFile(parser.value(QStringLiteral("physics-ranges")).toStdString());
    if (!loaded) {
        printError(loaded.error());
        return false;
    }
    ranges = std::move(*loaded);
    return true;
}

} // namespace loco::cli
