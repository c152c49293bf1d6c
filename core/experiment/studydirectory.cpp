// SPDX-License-Identifier: GPL-3.0-or-later
#include "studydirectory.h"

#include "atomicfile.h"
#include "boundedfile.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include <cmath>
#include <cstdio>

namespace loco {

namespace {

// A study file's JSON object; nullopt for a missing, unreadable or malformed one.
std::optional<QJsonObject> readJsonObject(const QString &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kStudyFile);
    if (!bytes)
        return std::nullopt;
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(*bytes, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return std::nullopt;
    return doc.object();
}

std::string cell(const QJsonValue &v)
{
    if (v.isNull() || v.isUndefined())
        return {};
    if (v.isDouble()) {
        const double d = v.toDouble();
        if (d == static_cast<double>(v.toInteger()) && std::abs(d) < 9007199254740992.0)
            return std::to_string(v.toInteger());
        return QString::number(d, 'g', QLocale::FloatingPointShortest).toStdString(); // round-trips exactly
    }
    std::string s = v.toString().toStdString();
    for (char &c : s) {
        if (c == ',' || c == '\n' || c == '"')
            c = ';';
    }
    return s;
}

// The runs.csv row of a run.json.
std::string indexRow(const QJsonObject &run)
{
    const QJsonObject s = run.value(QStringLiteral("settings")).toObject();
    const QJsonValue values[] = {
        run.value(QStringLiteral("id")), run.value(QStringLiteral("group")), run.value(QStringLiteral("robot")),
        run.value(QStringLiteral("robot_hash")), run.value(QStringLiteral("cpg")), run.value(QStringLiteral("method")),
        s.value(QStringLiteral("r_min")), s.value(QStringLiteral("vmax")), s.value(QStringLiteral("failures")),
        s.value(QStringLiteral("aggregate")), s.value(QStringLiteral("task")), run.value(QStringLiteral("repeat")),
        run.value(QStringLiteral("seed")), run.value(QStringLiteral("seconds")), run.value(QStringLiteral("best_fitness")),
        run.value(QStringLiteral("true_evaluations")), run.value(QStringLiteral("estimated_evaluations")),
        run.value(QStringLiteral("iterations")), run.value(QStringLiteral("wall_seconds"))};
    std::string row;
    for (const QJsonValue &v : values)
        row += (&v == &values[0] ? "" : ",") + cell(v);
    return row;
}

QJsonObject withoutProvenance(QJsonObject o)
{
    o.remove(QStringLiteral("provenance"));
    return o;
}

} // namespace

StudyDirectory::StudyDirectory(QString dir, const Study &study) : m_dir(std::move(dir))
{
    for (const PlannedRun &run : study.runs())
        m_ids.push_back(run.id);
    m_rows.resize(m_ids.size());
}

std::string StudyDirectory::indexHeader()
{
    return "id,group,robot,robot_hash,cpg,method,r_min,vmax,failures,aggregate,task,repeat,seed,seconds,"
           "best_fitness,true_evaluations,estimated_evaluations,iterations,wall_seconds";
}

std::size_t StudyDirectory::finishedCount() const
{
    std::size_t n = 0;
    for (const auto &row : m_rows)
        n += row.has_value();
    return n;
}

Result<StudyDirectory> StudyDirectory::create(const QString &dir, const Study &study)
{
    const QDir d(dir);
    if (d.exists(QStringLiteral("study.json")))
        return plainError(dir.toStdString() + " already holds a study; continue it with --resume or choose another --out");
    if (!QDir().mkpath(d.filePath(QStringLiteral("runs"))))
        return plainError(dir.toStdString() + ": cannot create the study directory");
    QJsonObject json = study.spec().json;
    json.insert(QStringLiteral("provenance"),
                QJsonObject{
                    {QStringLiteral("tool"), QStringLiteral("loco")},
                    {QStringLiteral("version"), QStringLiteral(LOCO_VERSION)},
                    {QStringLiteral("spec_sha256"),
                     QString::fromLatin1(QCryptographicHash::hash(study.specBytes(), QCryptographicHash::Sha256).toHex())},
                    {QStringLiteral("started"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                    {QStringLiteral("fitness_unit"), QStringLiteral("module-lengths")},
                });
    if (auto written = writeFileAtomically(d.filePath(QStringLiteral("study.json")), QJsonDocument(json).toJson()); !written)
        return written.error();
    StudyDirectory directory(dir, study);
    if (auto written = directory.writeIndex(); !written)
        return written.error();
    return directory;
}

Result<StudyDirectory> StudyDirectory::resume(const QString &dir, const Study &study)
{
    const QDir d(dir);
    const auto saved = readJsonObject(d.filePath(QStringLiteral("study.json")));
    if (!saved)
        return plainError(dir.toStdString() + " holds no study to resume (no readable study.json)");
    if (saved->value(QStringLiteral("provenance")).toObject().value(QStringLiteral("fitness_unit")).toString()
        != QLatin1String("module-lengths"))
        return plainError("--resume: the study in " + dir.toStdString()
                          + " was made before fitness counted distance in module lengths (its fitness is in metres); "
                          "resuming would mix the two scales, so start a new study");
    if (withoutProvenance(*saved) != study.spec().json) {
        QStringList differing;
        const QJsonObject theirs = withoutProvenance(*saved), ours = study.spec().json;
        for (const QString &key : theirs.keys() + ours.keys()) {
            if (theirs.value(key) != ours.value(key) && !differing.contains(key))
                differing.append(key);
        }
        return plainError("--resume: the spec differs from the one the study in " + dir.toStdString()
                          + " was started with (study.json); differing keys: "
                          + differing.join(QStringLiteral(", ")).toStdString());
    }
    QDir().mkpath(d.filePath(QStringLiteral("runs")));
    StudyDirectory directory(dir, study);
    for (std::size_t i = 0; i < directory.m_ids.size(); ++i) {
        const QString id = QString::fromStdString(directory.m_ids[i]);
        const auto run = readJsonObject(d.filePath(QStringLiteral("runs/") + id + QStringLiteral("/run.json")));
        if (!run || run->value(QStringLiteral("id")).toString() != id)
            continue; // unfinished (or never started): run again
        const PlannedRun &planned = study.runs()[i];
        const std::string hash = study.organisms()[static_cast<std::size_t>(planned.robot)].contentHash();
        if (run->value(QStringLiteral("robot_hash")).toString().toStdString() != hash)
            return plainError("--resume: robot " + planned.robotName + " has changed since run " + planned.id
                              + " was made (its robot_hash differs); start a new study");
        directory.m_rows[i] = indexRow(*run);
    }
    if (auto written = directory.writeIndex(); !written)
        return written.error();
    return directory;
}

Result<void> StudyDirectory::write(const RunResult &result)
{
    if (result.index >= m_ids.size())
        return plainError("a result for run " + std::to_string(result.index) + ", which this study does not have");
    const QDir d(m_dir);
    const QString runDir = d.filePath(QStringLiteral("runs/") + QString::fromStdString(m_ids[result.index]));
    if (!QDir().mkpath(runDir))
        return Error{runDir.toStdString(), 0, 0, "cannot create"};
    const QDir r(runDir);
    if (auto written = writeFileAtomically(r.filePath(QStringLiteral("history.csv")), result.historyCsv); !written)
        return written;
    if (auto written = writeFileAtomically(r.filePath(QStringLiteral("best.json")), result.bestJson); !written)
        return written;
    if (!result.failuresCsv.isEmpty()) {
        if (auto written = writeFileAtomically(r.filePath(QStringLiteral("failures.csv")), result.failuresCsv); !written)
            return written;
    }
    QJsonParseError parseError;
    const QJsonDocument run = QJsonDocument::fromJson(result.runJson, &parseError);
    if (parseError.error != QJsonParseError::NoError || !run.isObject())
        return plainError("run " + m_ids[result.index] + ": corrupt run.json result");
    if (auto written = writeFileAtomically(r.filePath(QStringLiteral("run.json")), result.runJson); !written)
        return written;
    m_rows[result.index] = indexRow(run.object());
    return writeIndex();
}

Result<void> StudyDirectory::writeIndex() const
{
    std::string csv = indexHeader() + "\n";
    for (const auto &row : m_rows) {
        if (row)
            csv += *row + "\n";
    }
    return writeFileAtomically(QDir(m_dir).filePath(QStringLiteral("runs.csv")), QByteArray::fromStdString(csv));
}

} // namespace loco
