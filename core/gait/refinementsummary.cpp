// SPDX-License-Identifier: GPL-3.0-or-later
#include "refinementsummary.h"

#include "qtstring.h"

#include <QJsonArray>

#include <cmath>

namespace loco {

QJsonObject refinementToJson(const RefinementSummary &s)
{
    QJsonArray trials;
    for (const RefinementSummary::Trial &t : s.trials)
        trials.append(QJsonObject{{QStringLiteral("fitness"), t.fitness}, {QStringLiteral("dx"), t.dx}});
    return QJsonObject{
        {QStringLiteral("method"), qs(s.method)},
        // A string: JSON numbers lose seeds above 2^53.
        {QStringLiteral("seed"), QString::number(s.seed)},
        {QStringLiteral("parameters"), qs(s.parameterSet)},
        {QStringLiteral("step"), s.step},
        {QStringLiteral("seconds"), s.seconds},
        {QStringLiteral("robot"), qs(s.robot)},
        {QStringLiteral("start_gait_sha256"), qs(s.startGaitHash)},
        {QStringLiteral("best_trial"), s.bestTrial},
        {QStringLiteral("trials"), trials},
    };
}

Result<RefinementSummary> refinementFromJson(const QJsonObject &o)
{
    auto fail = [](const std::string &message) { return plainError("refinement." + message); };
    RefinementSummary s;
    s.method = o.value(QStringLiteral("method")).toString().toStdString();
    if (s.method.empty())
        return fail("method must name the method");
    bool seedOk = false;
    s.seed = o.value(QStringLiteral("seed")).toString().toULongLong(&seedOk);
    if (!seedOk)
        return fail("seed must be a whole number in a string");
    s.parameterSet = o.value(QStringLiteral("parameters")).toString().toStdString();
    s.step = o.value(QStringLiteral("step")).toDouble(-1);
    s.seconds = o.value(QStringLiteral("seconds")).toDouble(-1);
    if (!(s.step > 0) || !(s.seconds > 0))
        return fail("step and seconds must be positive numbers");
    s.robot = o.value(QStringLiteral("robot")).toString().toStdString();
    s.startGaitHash = o.value(QStringLiteral("start_gait_sha256")).toString().toStdString();
    const QJsonArray trials = o.value(QStringLiteral("trials")).toArray();
    for (qsizetype i = 0; i < trials.size(); ++i) {
        const QJsonObject t = trials.at(i).toObject();
        const QJsonValue fitness = t.value(QStringLiteral("fitness"));
        const QJsonValue dx = t.value(QStringLiteral("dx"));
        if (!fitness.isDouble() || !dx.isDouble())
            return fail("trials[" + std::to_string(i) + "] needs numbers fitness and dx");
        s.trials.push_back({fitness.toDouble(), dx.toDouble()});
    }
    if (s.trials.empty())
        return fail("trials must list the trials, the start's first");
    const double best = o.value(QStringLiteral("best_trial")).toDouble(-1);
    if (!(best >= 0 && best < double(s.trials.size())) || best != std::floor(best))
        return fail("best_trial must be the index of one of the trials");
    s.bestTrial = static_cast<int>(best);
    return s;
}

} // namespace loco
