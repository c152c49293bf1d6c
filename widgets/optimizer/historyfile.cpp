// SPDX-License-Identifier: GPL-3.0-or-later
#include "historyfile.h"

#include "boundedfile.h"
#include "optim/optimizationrun.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonObject>

#include <map>

namespace loco {

namespace {

bool fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
    return false;
}

} // namespace

bool loadHistoryCsv(const QString &path, std::vector<ProgressRecord> &records, QString *error)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kHistory);
    if (!bytes)
        return fail(error, QString::fromStdString(bytes.error().toString()));
    const auto located = [&](int line, const QString &message) {
        return fail(error, QStringLiteral("%1:%2: %3").arg(path).arg(line).arg(message));
    };
    std::vector<ProgressRecord> read;
    std::map<QString, int> column;
    int lineNumber = 0;
    for (const QByteArray &raw : bytes->split('\n')) {
        const QString line = QString::fromUtf8(raw).trimmed();
        ++lineNumber;
        if (line.isEmpty())
            continue;
        const QStringList cells = line.split(QLatin1Char(','));
        if (column.empty()) {
            for (int i = 0; i < cells.size(); ++i)
                column[cells[i].trimmed()] = i;
            for (const char *required : {"iteration", "true_evaluations", "best", "mean"}) {
                if (!column.contains(QLatin1String(required)))
                    return located(lineNumber, QCoreApplication::translate("loco::HistoryFile", "not a history CSV: the header has no \"%1\" column").arg(QLatin1String(required)));
            }
            continue;
        }
        if (const int expected = static_cast<int>(column.size()); cells.size() != expected)
            return located(lineNumber, QCoreApplication::translate("loco::HistoryFile", "expected %n value(s), found %1", nullptr, expected).arg(cells.size()));
        bool ok = true;
        const auto value = [&](const char *name) {
            const auto it = column.find(QLatin1String(name));
            if (it == column.end())
                return 0.0;
            bool cellOk = false;
            const double v = cells[it->second].trimmed().toDouble(&cellOk);
            ok = ok && cellOk;
            return v;
        };
        ProgressRecord r;
        r.iteration = static_cast<int>(value("iteration"));
        r.trueEvaluations = static_cast<long long>(value("true_evaluations"));
        r.estimatedEvaluations = static_cast<long long>(value("estimated_evaluations"));
        r.bestFitness = value("best");
        r.meanFitness = value("mean");
        r.stdFitness = value("std");
        r.elapsedSeconds = value("elapsed_seconds");
        r.remainingSeconds = value("remaining_seconds");
        if (!ok)
            return located(lineNumber, QCoreApplication::translate("loco::HistoryFile", "a value is not a number"));
        read.push_back(r);
    }
    if (column.empty())
        return fail(error, QStringLiteral("%1: %2").arg(path, QCoreApplication::translate("loco::HistoryFile", "the file is empty")));
    records = std::move(read);
    return true;
}

bool loadCheckpointHistory(const QString &path, std::vector<ProgressRecord> &records, QString *error,
                           QString *description, QJsonObject *problemIdentity)
{
    const auto checkpoint = loadCheckpointFile(path.toStdString());
    if (!checkpoint)
        return fail(error, QStringLiteral("%1: %2").arg(path, QString::fromStdString(checkpoint.error().message)));
    const QJsonValue history = checkpoint->value(QStringLiteral("history"));
    if (!history.isArray())
        return fail(error, QStringLiteral("%1: %2").arg(path, QCoreApplication::translate("loco::HistoryFile", "not a checkpoint: it has no \"history\" list")));
    std::vector<ProgressRecord> read;
    for (const QJsonValue &v : history.toArray()) {
        if (!v.isObject())
            return fail(error, QStringLiteral("%1: %2").arg(path, QCoreApplication::translate("loco::HistoryFile", "corrupt checkpoint: a history entry is not an object")));
        read.push_back(ProgressRecord::fromJson(v.toObject()));
    }
    if (description) {
        const QJsonObject problem = checkpoint->value(QStringLiteral("problem")).toObject();
        *description = QStringLiteral("method=%1 seed=%2 robot=%3 cpg=%4 task=%5 seconds=%6 failures=%7 aggregate=%8")
                           .arg(checkpoint->value(QStringLiteral("method")).toString(),
                                checkpoint->value(QStringLiteral("seed")).toString(),
                                problem.value(QStringLiteral("organism_name")).toString(),
                                problem.value(QStringLiteral("cpg")).toString(),
                                problem.value(QStringLiteral("task")).toString(),
                                QString::number(problem.value(QStringLiteral("seconds")).toDouble()),
                                problem.value(QStringLiteral("failures")).toString(),
                                problem.value(QStringLiteral("aggregate")).toString());
    }
    if (problemIdentity)
        *problemIdentity = checkpoint->value(QStringLiteral("problem")).toObject();
    records = std::move(read);
    return true;
}

} // namespace loco
