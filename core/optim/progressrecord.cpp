// SPDX-License-Identifier: GPL-3.0-or-later
#include "progressrecord.h"

#include <cstdio>

namespace loco {

QJsonObject ProgressRecord::toJson() const
{
    return QJsonObject{
        {QStringLiteral("iteration"), iteration},
        {QStringLiteral("true_evaluations"), static_cast<double>(trueEvaluations)},
        {QStringLiteral("estimated_evaluations"), static_cast<double>(estimatedEvaluations)},
        {QStringLiteral("best"), bestFitness},
        {QStringLiteral("mean"), meanFitness},
        {QStringLiteral("std"), stdFitness},
        {QStringLiteral("elapsed_seconds"), elapsedSeconds},
        {QStringLiteral("remaining_seconds"), remainingSeconds},
    };
}

ProgressRecord ProgressRecord::fromJson(const QJsonObject &o)
{
    ProgressRecord r;
    r.iteration = o.value(QStringLiteral("iteration")).toInt();
    r.trueEvaluations = static_cast<long long>(o.value(QStringLiteral("true_evaluations")).toDouble());
    r.estimatedEvaluations = static_cast<long long>(o.value(QStringLiteral("estimated_evaluations")).toDouble());
    r.bestFitness = o.value(QStringLiteral("best")).toDouble();
    r.meanFitness = o.value(QStringLiteral("mean")).toDouble();
    r.stdFitness = o.value(QStringLiteral("std")).toDouble();
    r.elapsedSeconds = o.value(QStringLiteral("elapsed_seconds")).toDouble();
    r.remainingSeconds = o.value(QStringLiteral("remaining_seconds")).toDouble();
    return r;
}

std::string ProgressRecord::csvHeader()
{
    return "iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds";
}

std::string ProgressRecord::csvRow() const
{
    char buf[256];
    std::snprintf(buf, sizeof buf, "%d,%lld,%lld,%.17g,%.17g,%.17g,%.3f,%.3f", iteration, trueEvaluations,
                  estimatedEvaluations, bestFitness, meanFitness, stdFitness, elapsedSeconds, remainingSeconds);
    return buf;
}

} // namespace loco
