// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationrecording.h"

#include "atomicfile.h"
#include "boundedfile.h"
#include "textposition.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <map>

namespace loco {

bool CalibrationRecording::hasPoses() const
{
    for (const ProbeRecording &p : probes) {
        if (!p.poses.empty())
            return true;
    }
    return false;
}

std::vector<TelemetryGap> telemetryGaps(const CalibrationRecording &recording, double longerThan)
{
    std::vector<TelemetryGap> gaps;
    for (const ProbeRecording &p : recording.probes) {
        for (std::size_t i = 1; i < p.telemetry.size(); ++i) {
            const double gap = p.telemetry[i].t - p.telemetry[i - 1].t;
            if (gap > longerThan)
                gaps.push_back({p.probe.name, p.telemetry[i - 1].t, gap});
        }
    }
    return gaps;
}

namespace {

const QLatin1String kFormat("locostudio-calibration-recording");

QJsonArray numbers(const std::vector<double> &values)
{
    QJsonArray array;
    for (double v : values)
        array.append(v);
    return array;
}

QJsonObject probeToJson(const ProbeRecording &p)
{
    QJsonArray targets;
    for (const auto &row : p.probe.targets)
        targets.append(numbers(row));
    // One row per sample, t then the commanded angles then the actual ones:
    // a minute of telemetry stays a small file.
    QJsonArray telemetry;
    for (const CalibrationSample &s : p.telemetry) {
        QJsonArray row{s.t};
        for (double c : s.commanded)
            row.append(c);
        for (double a : s.actual)
            row.append(a);
        telemetry.append(row);
    }
    QJsonArray poses;
    for (const CalibrationPose &pose : p.poses)
        poses.append(QJsonArray{pose.t, pose.x, pose.y, pose.heading});
    return QJsonObject{{QStringLiteral("name"), QString::fromStdString(p.probe.name)},
                       {QStringLiteral("kind"), QLatin1String(probeKindName(p.probe.kind))},
                       {QStringLiteral("module"), p.probe.module},
                       {QStringLiteral("period"), p.probe.period},
                       {QStringLiteral("targets"), targets},
                       {QStringLiteral("telemetry"), telemetry},
                       {QStringLiteral("poses"), poses}};
}

// Byte offsets of the keys QJsonDocument does not keep: the top-level keys,
// and per element of the top-level "probes" array its own keys. The text
// is valid JSON when this runs, so a small scan suffices.
struct KeyOffsets
{
    std::map<QString, qsizetype> top;
    std::vector<qsizetype> probeStarts;
    std::vector<std::map<QString, qsizetype>> probeKeys;
};

KeyOffsets scanKeys(const QByteArray &bytes)
{
    KeyOffsets offsets;
    int depth = 0;
    bool expectKey = false;
    QString lastTopKey;
    for (qsizetype i = 0; i < bytes.size(); ++i) {
        const char c = bytes[i];
        if (c == '"') {
            const qsizetype start = i;
            QByteArray raw;
            for (++i; i < bytes.size() && bytes[i] != '"'; ++i) {
                if (bytes[i] == '\\')
                    raw += bytes[i++];
                raw += bytes[i];
            }
            if (!expectKey)
                continue;
            expectKey = false;
            const QString key = QJsonDocument::fromJson("[\"" + raw + "\"]").array().at(0).toString();
            if (depth == 1) {
                offsets.top.emplace(key, start);
                lastTopKey = key;
            } else if (depth == 3 && lastTopKey == QLatin1String("probes") && !offsets.probeKeys.empty()) {
                offsets.probeKeys.back().emplace(key, start);
            }
        } else if (c == '{' || c == '[') {
            ++depth;
            expectKey = c == '{';
            if (c == '{' && depth == 3 && lastTopKey == QLatin1String("probes")) {
                offsets.probeStarts.push_back(i);
                offsets.probeKeys.emplace_back();
            }
        } else if (c == '}' || c == ']') {
            --depth;
        } else if (c == ',') {
            expectKey = (depth == 1 || depth == 3);
        }
    }
    return offsets;
}

class RecordingReader
{
public:
    RecordingReader(const QByteArray &bytes, const std::string &file, const std::string &expectedHash)
        : m_bytes(bytes), m_file(file), m_expectedHash(expectedHash)
    {
    }

    Result<CalibrationRecording> read()
    {
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(m_bytes, &parseError);
        if (parseError.error != QJsonParseError::NoError)
            return at(parseError.offset, "malformed JSON: " + parseError.errorString().toStdString());
        if (!doc.isObject())
            return Error{m_file, 1, 1, "expected a calibration recording (a JSON object)"};
        m_keys = scanKeys(m_bytes);
        const QJsonObject o = doc.object();
        if (o.value(QStringLiteral("format")).toString() != kFormat)
            return atKey("format", "not a calibration recording: \"format\" must be \"" + std::string(kFormat.data())
                                       + "\"");
        CalibrationRecording r;
        const QJsonValue version = o.value(QStringLiteral("version"));
        if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toInt() < 1)
            return atKey("version", "version must be a positive integer");
        if (version.toInt() > CalibrationRecording::kVersion)
            return atKey("version", "version " + std::to_string(version.toInt())
                                        + " is newer than this program reads (" + std::to_string(CalibrationRecording::kVersion) + ")");
        r.version = version.toInt();
        for (auto [key, target] : {std::pair{"robot_id", &r.robotId}, {"firmware", &r.firmware},
                                   {"organism", &r.organismName}, {"organism_hash", &r.organismHash},
                                   {"date", &r.date}, {"source", &r.source}}) {
            const QJsonValue v = o.value(QLatin1String(key));
            if (!v.isString())
                return atKey(key, std::string(key) + " must be a string");
            *target = v.toString().toStdString();
        }
        if (!m_expectedHash.empty() && r.organismHash != m_expectedHash)
            return atKey("organism_hash", "recorded on another organism (\"" + r.organismName + "\", hash "
                                              + r.organismHash.substr(0, 12) + "…), not this one (hash "
                                              + m_expectedHash.substr(0, 12) + "…)");
        const QJsonValue modules = o.value(QStringLiteral("module_count"));
        if (!modules.isDouble() || modules.toInt() < 1 || modules.toDouble() != modules.toInt())
            return atKey("module_count", "module_count must be a positive integer");
        r.moduleCount = modules.toInt();
        const QJsonValue probes = o.value(QStringLiteral("probes"));
        if (!probes.isArray() || probes.toArray().isEmpty())
            return atKey("probes", "probes must be a non-empty array");
        const QJsonArray list = probes.toArray();
        for (qsizetype i = 0; i < list.size(); ++i) {
            auto probe = readProbe(list.at(i), static_cast<std::size_t>(i), r.moduleCount);
            if (!probe)
                return probe.error();
            r.probes.push_back(std::move(*probe));
        }
        return r;
    }

private:
    Error at(qsizetype offset, const std::string &message) const
    {
        const auto [line, column] = lineColumnAt(m_bytes, offset);
        return Error{m_file, line, column, message};
    }
    Error atKey(const char *key, const std::string &message) const
    {
        const auto it = m_keys.top.find(QLatin1String(key));
        return it == m_keys.top.end() ? Error{m_file, 1, 1, message + " (missing)"} : at(it->second, message);
    }
    Error atProbe(std::size_t index, const char *key, const std::string &message) const
    {
        const std::string text = "probes[" + std::to_string(index) + "]: " + message;
        if (index < m_keys.probeKeys.size()) {
            const auto &keys = m_keys.probeKeys[index];
            const auto it = keys.find(QLatin1String(key));
            return at(it != keys.end() ? it->second : m_keys.probeStarts[index], text);
        }
        return atKey("probes", text);
    }

    // A row of `count` finite numbers, or why not.
    static std::optional<std::string> readRow(const QJsonValue &value, std::size_t count, std::vector<double> &out)
    {
        if (!value.isArray() || static_cast<std::size_t>(value.toArray().size()) != count)
            return "expected " + std::to_string(count) + " numbers";
        out.clear();
        for (const QJsonValue &v : value.toArray()) {
            if (!v.isDouble() || !std::isfinite(v.toDouble()))
                return std::string("expected only numbers");
            out.push_back(v.toDouble());
        }
        return std::nullopt;
    }

    Result<ProbeRecording> readProbe(const QJsonValue &value, std::size_t index, int moduleCount) const
    {
        if (!value.isObject())
            return atProbe(index, "", "expected an object");
        const QJsonObject o = value.toObject();
        ProbeRecording p;
        if (!o.value(QStringLiteral("name")).isString())
            return atProbe(index, "name", "name must be a string");
        p.probe.name = o.value(QStringLiteral("name")).toString().toStdString();
        const QString kind = o.value(QStringLiteral("kind")).toString();
        bool known = false;
        for (ProbeKind k : {ProbeKind::Step, ProbeKind::Chirp, ProbeKind::Gait}) {
            if (kind == QLatin1String(probeKindName(k))) {
                p.probe.kind = k;
                known = true;
            }
        }
        if (!known)
            return atProbe(index, "kind", "kind must be \"step\", \"chirp\" or \"gait\"");
        const QJsonValue module = o.value(QStringLiteral("module"));
        if (!module.isDouble() || module.toInt() < -1 || module.toInt() >= moduleCount || module.toDouble() != module.toInt())
            return atProbe(index, "module", "module must be an integer from -1 to " + std::to_string(moduleCount - 1));
        p.probe.module = module.toInt();
        const QJsonValue period = o.value(QStringLiteral("period"));
        if (!period.isDouble() || !(period.toDouble() > 0 && period.toDouble() <= 1))
            return atProbe(index, "period", "period must be in (0, 1] s");
        p.probe.period = period.toDouble();
        const auto n = static_cast<std::size_t>(moduleCount);
        std::vector<double> row;
        const QJsonArray targets = o.value(QStringLiteral("targets")).toArray();
        if (targets.isEmpty())
            return atProbe(index, "targets", "targets must be a non-empty array of rows");
        for (qsizetype k = 0; k < targets.size(); ++k) {
            if (auto bad = readRow(targets.at(k), n, row))
                return atProbe(index, "targets", "targets row " + std::to_string(k) + ": " + *bad);
            p.probe.targets.push_back(row);
        }
        const QJsonArray telemetry = o.value(QStringLiteral("telemetry")).toArray();
        double last = -1;
        for (qsizetype k = 0; k < telemetry.size(); ++k) {
            if (auto bad = readRow(telemetry.at(k), 1 + 2 * n, row))
                return atProbe(index, "telemetry", "telemetry row " + std::to_string(k) + ": " + *bad
                                                       + " (t, then commanded and actual per module)");
            if (row[0] < last)
                return atProbe(index, "telemetry", "telemetry row " + std::to_string(k) + ": time goes backwards");
            last = row[0];
            p.telemetry.push_back({row[0], {row.begin() + 1, row.begin() + 1 + static_cast<std::ptrdiff_t>(n)},
                                   {row.begin() + 1 + static_cast<std::ptrdiff_t>(n), row.end()}});
        }
        if (p.telemetry.empty())
            return atProbe(index, "telemetry", "telemetry must be a non-empty array of rows");
        const QJsonValue poses = o.value(QStringLiteral("poses"));
        if (!poses.isUndefined() && !poses.isArray())
            return atProbe(index, "poses", "poses must be an array of [t, x, y, heading] rows");
        const QJsonArray poseRows = poses.toArray();
        for (qsizetype k = 0; k < poseRows.size(); ++k) {
            if (auto bad = readRow(poseRows.at(k), 4, row))
                return atProbe(index, "poses", "poses row " + std::to_string(k) + ": " + *bad + " (t, x, y, heading)");
            p.poses.push_back({row[0], row[1], row[2], row[3]});
        }
        return p;
    }

    const QByteArray &m_bytes;
    std::string m_file;
    std::string m_expectedHash;
    KeyOffsets m_keys;
};

} // namespace

QByteArray calibrationRecordingToJson(const CalibrationRecording &r)
{
    QJsonArray probes;
    for (const ProbeRecording &p : r.probes)
        probes.append(probeToJson(p));
    const QJsonObject o{{QStringLiteral("format"), kFormat},
                        {QStringLiteral("version"), r.version},
                        {QStringLiteral("robot_id"), QString::fromStdString(r.robotId)},
                        {QStringLiteral("firmware"), QString::fromStdString(r.firmware)},
                        {QStringLiteral("organism"), QString::fromStdString(r.organismName)},
                        {QStringLiteral("organism_hash"), QString::fromStdString(r.organismHash)},
                        {QStringLiteral("module_count"), r.moduleCount},
                        {QStringLiteral("date"), QString::fromStdString(r.date)},
                        {QStringLiteral("source"), QString::fromStdString(r.source)},
                        {QStringLiteral("probes"), probes}};
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

Result<CalibrationRecording> parseCalibrationRecording(const QByteArray &json, const std::string &file,
                                                       const std::string &expectedOrganismHash)
{
    return RecordingReader(json, file, expectedOrganismHash).read();
}

Result<CalibrationRecording> loadCalibrationRecording(const QString &path, const std::string &expectedOrganismHash)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kCalibrationRecording);
    if (!bytes)
        return bytes.error();
    return parseCalibrationRecording(*bytes, path.toStdString(), expectedOrganismHash);
}

Result<void> saveCalibrationRecording(const CalibrationRecording &recording, const QString &path)
{
    return writeFileAtomically(path, calibrationRecordingToJson(recording));
}

std::string calibrationRecordingHash(const CalibrationRecording &recording)
{
    return QCryptographicHash::hash(calibrationRecordingToJson(recording), QCryptographicHash::Sha256).toHex().toStdString();
}

} // namespace loco
