// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizersettings.h"

#include <cmath>

namespace loco {

namespace {

const QLatin1String kRepeatsKey("repeats");
const QLatin1String kCheckpointKey("checkpoint");
const QLatin1String kCalibrationKey("calibration");

} // namespace

OptimizationRequest OptimizerSettings::studioRequest()
{
    OptimizationRequest r;
    r.structuredStarts = kDefaultStructuredStarts && r.method == "cmaes";
    return r;
}

OptimizerSettings OptimizerSettings::forAnotherRobot() const
{
    OptimizerSettings s = *this;
    s.request.scenarios.reset();
    s.request.scenarioSource = OptimizationRequest().scenarioSource;
    return s;
}

QJsonObject OptimizerSettings::toJson() const
{
    QJsonObject o = request.toJson();
    o.insert(kRepeatsKey, repeats);
    o.insert(kCheckpointKey, checkpointPath);
    if (calibration)
        o.insert(kCalibrationKey, calibration->toJson());
    return o;
}

std::optional<OptimizerSettings> OptimizerSettings::fromJson(const QJsonObject &object, QString *error)
{
    const auto fail = [&](const QString &message) {
        if (error)
            *error = message;
        return std::nullopt;
    };
    OptimizerSettings s;
    if (object.isEmpty())
        return s; // a project that never kept settings: the studio's defaults
    const auto request = OptimizationRequest::fromJson(object);
    if (!request)
        return fail(request.error().text());
    s.request = *request;
    const QJsonValue repeats = object.value(kRepeatsKey);
    if (!repeats.isUndefined()) {
        const double n = repeats.toDouble(-1);
        if (!repeats.isDouble() || n != std::floor(n) || n < 1 || n > kMaxRepeats)
            return fail(QStringLiteral("repeats must be a whole number 1..%1").arg(kMaxRepeats));
        s.repeats = static_cast<int>(n);
    }
    const QJsonValue checkpoint = object.value(kCheckpointKey);
    if (!checkpoint.isUndefined() && !checkpoint.isString())
        return fail(QStringLiteral("checkpoint must be a file name (a string)"));
    s.checkpointPath = checkpoint.toString();
    const QJsonValue calibration = object.value(kCalibrationKey);
    if (!calibration.isUndefined()) {
        if (!calibration.isObject())
            return fail(QStringLiteral("calibration must be an object"));
        QString why;
        s.calibration = PhysicsCalibration::fromJson(calibration.toObject(), &why);
        if (!s.calibration)
            return fail(why);
    }
    return s;
}

} // namespace loco
