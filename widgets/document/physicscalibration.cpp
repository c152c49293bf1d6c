// SPDX-License-Identifier: GPL-3.0-or-later
#include "physicscalibration.h"

#include "gait/simconfigjson.h"
#include "setsettingscommand.h"
#include "studiodocument.h"

#include <QCoreApplication>

namespace loco {

QJsonObject PhysicsCalibration::toJson() const
{
    return QJsonObject{{QStringLiteral("robot"), robot},
                       {QStringLiteral("date"), date},
                       {QStringLiteral("sim"), simConfigToJson(physics)}};
}

std::optional<PhysicsCalibration> PhysicsCalibration::fromJson(const QJsonObject &object, QString *error)
{
    const auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    PhysicsCalibration c;
    const QJsonValue robot = object.value(QStringLiteral("robot")), date = object.value(QStringLiteral("date"));
    if (!robot.isString())
        return fail(QStringLiteral("calibration.robot must be a string"));
    if (!date.isString())
        return fail(QStringLiteral("calibration.date must be a string"));
    c.robot = robot.toString();
    c.date = date.toString();
    const QJsonValue sim = object.value(QStringLiteral("sim"));
    if (!sim.isObject())
        return fail(QStringLiteral("calibration.sim must be an object of physics settings"));
    const auto physics = simConfigFromJson(sim.toObject());
    if (!physics)
        return fail(QStringLiteral("calibration.") + QString::fromStdString(physics.error().message));
    c.physics = *physics;
    return c;
}

void applyCalibration(StudioDocument &document, const PhysicsCalibration &calibration)
{
    OptimizerSettings next = document.settings();
    next.request.sim = calibration.physics;
    next.calibration = calibration;
    const QString robot = calibration.robot;
    document.undoStack()->push(new SetSettingsCommand(&document, next, QString(), [robot] {
        return QCoreApplication::translate("loco::PhysicsCalibration", "Apply the calibration of %1").arg(robot);
    }));
}

} // namespace loco
