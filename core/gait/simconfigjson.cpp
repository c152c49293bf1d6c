// SPDX-License-Identifier: GPL-3.0-or-later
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

Result<SimConfig> simConfigFromJson(const QJsonObject &object)
{
    const auto failure = [](std::string message) { return Error{{}, 0, 0, std::move(message)}; };
    SimConfig config;
    for (const SimConfigField &f : simConfigFields()) {
        const QJsonValue v = object.value(QLatin1String(f.name));
        if (v.isUndefined())
            continue;
        if (!v.isDouble())
            return failure(std::string("sim_config.") + f.name + " must be a number");
        if (auto checked = checkFieldValue(f, v.toDouble()); !checked)
            return failure(std::string("sim_config.") + f.name + " " + checked.error().message);
        setFieldValue(config, f, v.toDouble());
    }
    const QJsonValue solver = object.value(QStringLiteral("solver"));
    if (!solver.isUndefined()) {
        if (solver.toString() == QLatin1String("step"))
            config.solver = StepSolver::Step;
        else if (solver.toString() == QLatin1String("quickstep"))
            config.solver = StepSolver::QuickStep;
        else
            return failure("sim_config.solver must be \"step\" or \"quickstep\"");
    }
    if (auto valid = validateSimConfig(config); !valid)
        return failure("sim_config." + valid.error().message);
    return config;
}

} // namespace loco
