#include "simconfigjson.h"

#include <QJsonValue>

namespace loco {

QJsonObject simConfigToJson(const SimConfig &config)
{
    QJsonObject object;
    for (const SimConfigField &f : simConfigFields()) {
        if (f.member)
            object.insert(QLatin1String(f.name), config.*f.member);
        else
            object.insert(QLatin1String(f.name), config.*f.intMember);
    }
    object.insert(QStringLiteral("solver"), QString::fromUtf8(solverName(config.solver).data()));
    return object;
}

std::optional<SimConfig> simConfigFromJson(const QJsonObject &object, std::string &error)
{
    SimConfig config;
    for (const SimConfigField &f : simConfigFields()) {
        const QJsonValue v = object.value(QLatin1String(f.name));
        if (v.isUndefined())
            continue;
        if (!v.isDouble()) {
            error = std::string("sim_config.") + f.name + " must be a number";
            return std::nullopt;
        }
        if (auto problem = checkFieldValue(f, v.toDouble())) {
            error = std::string("sim_config.") + f.name + " " + *problem;
            return std::nullopt;
        }
        setFieldValue(config, f, v.toDouble());
    }
    const QJsonValue solver = object.value(QStringLiteral("solver"));
    if (!solver.isUndefined()) {
        if (solver.toString() == QLatin1String("step"))
            config.solver = StepSolver::Step;
        else if (solver.toString() == QLatin1String("quickstep"))
            config.solver = StepSolver::QuickStep;
        else {
            error = "sim_config.solver must be \"step\" or \"quickstep\"";
            return std::nullopt;
        }
    }
    if (auto problem = validateSimConfig(config)) {
        error = "sim_config." + *problem;
        return std::nullopt;
    }
    return config;
}

} // namespace loco
