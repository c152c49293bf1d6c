// SPDX-License-Identifier: GPL-3.0-or-later
#include "refinementrecord.h"

#include "atomicfile.h"
#include "boundedfile.h"
#include "qtstring.h"
#include "textposition.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {

namespace {

constexpr int kRecordVersion = 1;

QByteArray headerLine(const RefinementHeader &h)
{
    const QJsonObject o{
        {QStringLiteral("format"), QStringLiteral("locostudio-refinement-record")},
        {QStringLiteral("version"), kRecordVersion},
        // Who wrote it, for people: a resume compares what makes the candidates, not this.
        {QStringLiteral("tool"), QStringLiteral("loco " LOCO_VERSION)},
        {QStringLiteral("method"), qs(h.method)},
        {QStringLiteral("seed"), QString::number(h.seed)},
        {QStringLiteral("parameters"), qs(h.parameterSet)},
        {QStringLiteral("step"), h.step},
        {QStringLiteral("trials"), h.trials},
        {QStringLiteral("seconds"), h.seconds},
        {QStringLiteral("robot"), qs(h.robot)},
        {QStringLiteral("start_gait_sha256"), qs(h.startGaitHash)},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n';
}

QByteArray trialLine(const RecordedTrial &t)
{
    QJsonArray parameters;
    for (double p : t.parameters)
        parameters.append(p); // Qt writes the shortest text that reads back to the same double
    const QJsonObject o{
        {QStringLiteral("parameters"), parameters},
        {QStringLiteral("fitness"), t.fitness},
        {QStringLiteral("dx"), t.motion.dx},
        {QStringLiteral("dy"), t.motion.dy},
        {QStringLiteral("dheading"), t.motion.dheading},
        {QStringLiteral("time"), qs(t.time)},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n';
}

} // namespace

Result<RefinementRecord> RefinementRecord::create(const std::string &path, const RefinementHeader &header)
{
    RefinementRecord record(path, header);
    if (Result<void> written = record.rewrite(header); !written)
        return written.error();
    return record;
}

Result<void> RefinementRecord::rewrite(const RefinementHeader &header)
{
    m_header = header;
    QByteArray text = headerLine(m_header);
    for (const RecordedTrial &t : m_trials)
        text += trialLine(t);
    return writeFileAtomically(qs(m_path), text);
}

Result<void> RefinementRecord::append(const RecordedTrial &trial)
{
    QFile file(qs(m_path));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Append))
        return Error{m_path, 0, 0, "cannot append to the refinement record: " + file.errorString().toStdString()};
    const QByteArray line = trialLine(trial);
    if (file.write(line) != line.size() || !file.flush())
        return Error{m_path, 0, 0, "cannot write the refinement record: " + file.errorString().toStdString()};
    file.close();
    m_trials.push_back(trial);
    return success();
}

Result<RefinementRecord> RefinementRecord::load(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kRefinementRecord);
    if (!bytes)
        return bytes.error();
    const QByteArray &text = *bytes;
    const QList<QByteArray> lines = text.split('\n');
    auto fail = [&](int line, int column, const std::string &message) { return Error{path, line, column, message}; };

    RefinementRecord record(path, {});
    qsizetype offset = 0;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QByteArray &line = lines[i];
        const int lineNo = static_cast<int>(i) + 1;
        const bool last = i + 1 == lines.size();
        const qsizetype lineStart = offset;
        offset += line.size() + 1;
        if (line.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
        if (error.error != QJsonParseError::NoError || !doc.isObject()) {
            if (last && i > 0)
                break; // cut short while it was written: that trial did not finish
            const auto [l, c] = lineColumnAt(std::string_view(text.constData() + lineStart, line.size()),
                                             error.error == QJsonParseError::NoError ? 0 : error.offset);
            (void)l;
            return fail(lineNo, c, error.error == QJsonParseError::NoError
                                       ? "expected a JSON object"
                                       : "malformed JSON: " + error.errorString().toStdString());
        }
        const QJsonObject o = doc.object();
        if (i == 0) {
            if (o.value(QStringLiteral("format")).toString() != QLatin1String("locostudio-refinement-record"))
                return fail(1, 1, "not a refinement record: \"format\" must be \"locostudio-refinement-record\"");
            if (o.value(QStringLiteral("version")).toInt(-1) != kRecordVersion)
                return fail(1, 1, "unsupported refinement record version (this version reads 1)");
            RefinementHeader &h = record.m_header;
            h.method = o.value(QStringLiteral("method")).toString().toStdString();
            bool seedOk = false;
            h.seed = o.value(QStringLiteral("seed")).toString().toULongLong(&seedOk);
            h.parameterSet = o.value(QStringLiteral("parameters")).toString().toStdString();
            h.step = o.value(QStringLiteral("step")).toDouble(-1);
            h.trials = o.value(QStringLiteral("trials")).toInt(-1);
            h.seconds = o.value(QStringLiteral("seconds")).toDouble(-1);
            h.robot = o.value(QStringLiteral("robot")).toString().toStdString();
            h.startGaitHash = o.value(QStringLiteral("start_gait_sha256")).toString().toStdString();
            if (!seedOk || h.method.empty() || !(h.step > 0) || h.trials < 1 || !(h.seconds > 0))
                return fail(1, 1, "the record's header needs method, seed, step, trials and seconds");
            continue;
        }
        RecordedTrial t;
        const QJsonArray parameters = o.value(QStringLiteral("parameters")).toArray();
        for (const QJsonValue &p : parameters) {
            if (!p.isDouble())
                return fail(lineNo, 1, "trial " + std::to_string(i - 1) + ": parameters must be numbers");
            t.parameters.push_back(p.toDouble());
        }
        const QJsonValue fitness = o.value(QStringLiteral("fitness"));
        if (t.parameters.empty() || !fitness.isDouble())
            return fail(lineNo, 1, "trial " + std::to_string(i - 1) + " needs parameters and a fitness");
        t.fitness = fitness.toDouble();
        t.motion.dx = o.value(QStringLiteral("dx")).toDouble();
        t.motion.dy = o.value(QStringLiteral("dy")).toDouble();
        t.motion.dheading = o.value(QStringLiteral("dheading")).toDouble();
        t.time = o.value(QStringLiteral("time")).toString().toStdString();
        record.m_trials.push_back(std::move(t));
    }
    if (record.m_header.method.empty())
        return fail(1, 1, "not a refinement record: it is empty");
    return record;
}

} // namespace loco
