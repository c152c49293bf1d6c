// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationfile.h"

#include "gait/simconfigjson.h"

#include <QJsonArray>

#include <cstdio>

namespace loco {

namespace {

QJsonArray numbers(const std::vector<double> &values)
{
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

QJsonArray displacements(const ReplayResiduals &before, const ReplayResiduals &after)
{
    QJsonArray list;
    for (std::size_t i = 0; i < after.recorded.size() && i < before.predicted.size(); ++i)
        list.append(QJsonObject{{QStringLiteral("probe"), QString::fromStdString(after.recorded[i].probe)},
                                {QStringLiteral("recorded_dx"), after.recorded[i].forward},
                                {QStringLiteral("predicted_dx_before"), before.predicted[i].forward},
                                {QStringLiteral("predicted_dx_after"), after.predicted[i].forward}});
    return list;
}

std::string format(const char *pattern, double a, double b = 0, double c = 0, double d = 0)
{
    char text[160];
    std::snprintf(text, sizeof text, pattern, a, b, c, d);
    return text;
}

} // namespace

QJsonObject calibrationBlockJson(const CalibrationFit &fit, const CalibrationRecording &recording)
{
    QJsonArray parameters;
    for (const FittedParameter &p : fit.parameters)
        parameters.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(p.name)},
                                      {QStringLiteral("before"), p.before},
                                      {QStringLiteral("value"), p.value},
                                      {QStringLiteral("determined_low"), p.low},
                                      {QStringLiteral("determined_high"), p.high}});
    return QJsonObject{
        {QStringLiteral("robot_id"), QString::fromStdString(recording.robotId)},
        {QStringLiteral("firmware"), QString::fromStdString(recording.firmware)},
        {QStringLiteral("organism_hash"), QString::fromStdString(recording.organismHash)},
        {QStringLiteral("date"), QString::fromStdString(recording.date)},
        {QStringLiteral("recording_sha256"), QString::fromStdString(calibrationRecordingHash(recording))},
        {QStringLiteral("poses"), recording.hasPoses()},
        {QStringLiteral("method"), QLatin1String(fitMethodName(fit.method))},
        {QStringLiteral("simulations"), static_cast<double>(fit.simulations)},
        {QStringLiteral("parameters"), parameters},
        {QStringLiteral("cost_before"), fit.residualsBefore.cost},
        {QStringLiteral("cost_after"), fit.residualsAfter.cost},
        {QStringLiteral("joint_rms_before"), fit.residualsBefore.jointRms},
        {QStringLiteral("joint_rms_after"), fit.residualsAfter.jointRms},
        {QStringLiteral("module_rms_before"), numbers(fit.residualsBefore.moduleRms)},
        {QStringLiteral("module_rms_after"), numbers(fit.residualsAfter.moduleRms)},
        {QStringLiteral("displacements"), displacements(fit.residualsBefore, fit.residualsAfter)},
    };
}

QJsonObject calibrationFileJson(const CalibrationFit &fit, const CalibrationRecording &recording)
{
    QJsonObject o = simConfigToJson(fit.after);
    o.insert(QStringLiteral("calibration"), calibrationBlockJson(fit, recording));
    return o;
}

std::string calibrationReportText(const CalibrationFit &fit, const CalibrationRecording &recording)
{
    std::string text = "calibration of " + recording.robotId + " (" + recording.organismName + ", " + recording.date
                       + "), " + std::to_string(recording.probes.size()) + " probes"
                       + (recording.hasPoses() ? "" : ", joint angles only (no pose source)") + "\n";
    text += "fit: " + std::string(fitMethodName(fit.method)) + ", " + std::to_string(fit.simulations)
            + " simulations; cost " + format("%.5g -> %.5g", fit.residualsBefore.cost, fit.residualsAfter.cost) + "\n";
    for (const FittedParameter &p : fit.parameters)
        text += "  " + p.name + std::string(18 - std::min<std::size_t>(17, p.name.size()), ' ')
                + format("%10.4g -> %-10.4g determined in [%.4g, %.4g]\n", p.before, p.value, p.low, p.high);
    text += "joint RMS per module (rad), before -> after:\n";
    for (std::size_t m = 0; m < fit.residualsAfter.moduleRms.size(); ++m)
        text += "  module " + std::to_string(m + 1)
                + format("  %.4f -> %.4f\n", fit.residualsBefore.moduleRms[m], fit.residualsAfter.moduleRms[m]);
    for (std::size_t i = 0; i < fit.residualsAfter.recorded.size(); ++i)
        text += "  " + fit.residualsAfter.recorded[i].probe
                + format(": dx recorded %.4f m, predicted %.4f before, %.4f after\n",
                         fit.residualsAfter.recorded[i].forward, fit.residualsBefore.predicted[i].forward,
                         fit.residualsAfter.predicted[i].forward);
    return text;
}

} // namespace loco
