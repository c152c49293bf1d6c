// SPDX-License-Identifier: GPL-3.0-or-later
#include "failurematrixcsv.h"

#include <QStringList>

namespace loco {

namespace {

QString quoted(const QString &field)
{
    QString inner = field;
    inner.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + inner + QLatin1Char('"');
}

} // namespace

QString failureMatrixCsv(const FailureMatrix &matrix)
{
    QStringList header{QStringLiteral("scenario"), QStringLiteral("failed")};
    for (const QString &name : matrix.gaitNames)
        header << quoted(name);
    QString csv = header.join(QLatin1Char(',')) + QLatin1Char('\n');
    for (std::size_t s = 0; s < matrix.scenarios.size(); ++s) {
        const FailureScenario &scenario = matrix.scenarios[s];
        QStringList row{quoted(scenario.isHealthy() ? QStringLiteral("none")
                                                    : QString::fromStdString(scenario.toString())),
                        QString::number(FailureMatrix::failedCount(scenario))};
        for (const auto &column : matrix.fitness)
            row << (s < column.size() ? QString::number(column[s], 'g', 10) : QString());
        csv += row.join(QLatin1Char(',')) + QLatin1Char('\n');
    }
    return csv;
}

} // namespace loco
