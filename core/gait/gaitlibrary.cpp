// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitlibrary.h"
#include "textposition.h"

#include "atomicfile.h"
#include "boundedfile.h"
#include "organism/gridlimits.h"
#include "qtstring.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <map>

namespace loco {

namespace {

constexpr const char *kFormatName = "locostudio-gait-library";

// Byte offset of every value of valid JSON by its path ("entries[2].gait"):
// an object member at its key's opening quote, an array item where it
// starts. QJsonDocument keeps no positions, and a library's errors (an
// unknown key, a duplicate scenario, a gait for another robot) must point
// at their place in the file. Keys with escapes are stored as written.
class JsonPlaces
{
public:
    explicit JsonPlaces(const QByteArray &json) : m_json(json) { value(std::string()); }

    // The place of `path`, else of its nearest enclosing value, else the start.
    qsizetype at(std::string path) const
    {
        for (;;) {
            if (const auto it = m_offsets.find(path); it != m_offsets.end())
                return it->second;
            const std::size_t cut = path.find_last_of(".[");
            if (cut == std::string::npos)
                return 0;
            path.resize(cut);
        }
    }

private:
    void spaces()
    {
        while (m_at < m_json.size() && (m_json[m_at] == ' ' || m_json[m_at] == '\n' || m_json[m_at] == '\r'
                                        || m_json[m_at] == '\t'))
            ++m_at;
    }
    std::string string()
    {
        std::string raw;
        for (++m_at; m_at < m_json.size() && m_json[m_at] != '"'; ++m_at) {
            if (m_json[m_at] == '\\' && m_at + 1 < m_json.size())
                raw += m_json[m_at++];
            raw += m_json[m_at];
        }
        ++m_at; // the closing quote
        return raw;
    }
    void value(const std::string &path)
    {
        spaces();
        if (m_at >= m_json.size())
            return;
        const char c = m_json[m_at];
        if (c == '{' || c == '[') {
            ++m_at;
            for (int index = 0;; ++index) {
                spaces();
                if (m_at >= m_json.size() || m_json[m_at] == '}' || m_json[m_at] == ']') {
                    ++m_at;
                    return;
                }
                if (m_json[m_at] == ',') {
                    ++m_at;
                    spaces();
                }
                if (c == '{') {
                    const qsizetype keyAt = m_at;
                    const std::string key = string();
                    const std::string member = path.empty() ? key : path + "." + key;
                    m_offsets.emplace(member, keyAt);
                    spaces();
                    ++m_at; // the colon
                    value(member);
                } else {
                    const std::string item = path + "[" + std::to_string(index) + "]";
                    spaces();
                    m_offsets.emplace(item, m_at);
                    value(item);
                }
            }
        }
        if (c == '"') {
            string();
            return;
        }
        while (m_at < m_json.size() && m_json[m_at] != ',' && m_json[m_at] != '}' && m_json[m_at] != ']')
            ++m_at;
    }

    const QByteArray &m_json;
    qsizetype m_at = 0;
    std::map<std::string, qsizetype> m_offsets;
};

QJsonObject provenanceToJson(const Provenance &p)
{
    QJsonObject object{{QStringLiteral("tool"), qs(p.tool)}, {QStringLiteral("method"), qs(p.method)}};
    // A string: a 64-bit seed does not fit a JSON number exactly.
    if (p.seed)
        object.insert(QStringLiteral("seed"), QString::number(*p.seed));
    if (!p.settings.empty())
        object.insert(QStringLiteral("settings"), qs(p.settings));
    if (p.trueEvaluations)
        object.insert(QStringLiteral("true_evaluations"), static_cast<double>(*p.trueEvaluations));
    return object;
}

QJsonObject gaitObject(const Gait &gait)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(gaitToJson(gait))).object();
}

QJsonValue optionalNumber(const std::optional<double> &value)
{
    return value ? QJsonValue(*value) : QJsonValue();
}

} // namespace

std::string gaitLibraryToJson(const GaitLibrary &library)
{
    QJsonArray entries;
    for (const GaitLibraryEntry &entry : library.entries) {
        QJsonObject object{{QStringLiteral("scenario"), qs(entry.scenario.toString())},
                           {QStringLiteral("gait"), gaitObject(entry.gait)}};
        if (entry.healthyFitness)
            object.insert(QStringLiteral("healthy_fitness"), optionalNumber(entry.healthyFitness));
        if (entry.robustFitness)
            object.insert(QStringLiteral("robust_fitness"), optionalNumber(entry.robustFitness));
        entries.append(object);
    }
    QJsonObject root{
        {QStringLiteral("format"), QLatin1String(kFormatName)},
        {QStringLiteral("version"), GaitLibrary::kFormatVersion},
        {QStringLiteral("organism"),
         QJsonObject{{QStringLiteral("name"), qs(library.organismName)},
                     {QStringLiteral("hash"), qs(library.organismHash)},
                     {QStringLiteral("modules"), library.moduleCount}}},
        {QStringLiteral("provenance"), provenanceToJson(library.provenance)},
        {QStringLiteral("entries"), entries},
    };
    if (library.robust)
        root.insert(QStringLiteral("robust"), gaitObject(*library.robust));
    return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

Result<GaitLibrary> gaitLibraryFromJson(std::string_view json, const std::string &fileName)
{
    const QByteArray bytes(json.data(), static_cast<qsizetype>(json.size()));
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const auto [line, column] = lineColumnAt(json, static_cast<std::size_t>(parseError.offset));
        return Error{fileName, line, column, "malformed JSON: " + parseError.errorString().toStdString()};
    }
    if (!doc.isObject())
        return Error{fileName, 1, 1, "expected a JSON object (a LocoStudio gait library)"};
    const JsonPlaces places(bytes);
    auto fail = [&](const std::string &path, std::string message) {
        const auto [line, column] = lineColumnAt(json, static_cast<std::size_t>(places.at(path)));
        return Error{fileName, line, column, std::move(message)};
    };
    // Every key this version reads; anything else is a typo or a newer file.
    auto unknownKey = [&](const QJsonObject &object, const std::string &path,
                          std::initializer_list<const char *> known) -> std::optional<Error> {
        for (const QString &key : object.keys()) {
            bool ok = false;
            for (const char *name : known)
                ok = ok || key == QLatin1String(name);
            if (!ok) {
                const std::string where = (path.empty() ? "" : path + ".") + key.toStdString();
                return fail(where, "unknown key \"" + where + "\"");
            }
        }
        return std::nullopt;
    };

    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormatName))
        return fail("format", std::string("not a LocoStudio gait library: \"format\" must be \"") + kFormatName + "\"");
    if (auto bad = unknownKey(root, "", {"format", "version", "organism", "provenance", "entries", "robust"}))
        return *bad;
    const QJsonValue versionValue = root.value(QStringLiteral("version"));
    const int version = versionValue.isDouble() ? versionValue.toInt(-1) : -1;
    if (version != GaitLibrary::kFormatVersion)
        return fail("version", "unsupported gait library version " + (versionValue.isDouble() ? std::to_string(version)
                                                                                                : std::string("(none)"))
                                   + " (this version reads " + std::to_string(GaitLibrary::kFormatVersion) + ")");

    GaitLibrary library;
    const QJsonObject organism = root.value(QStringLiteral("organism")).toObject();
    if (auto bad = unknownKey(organism, "organism", {"name", "hash", "modules"}))
        return *bad;
    library.organismName = organism.value(QStringLiteral("name")).toString().toStdString();
    library.organismHash = organism.value(QStringLiteral("hash")).toString().toStdString();
    library.moduleCount = organism.value(QStringLiteral("modules")).toInt(0);
    if (library.organismHash.size() != 64 || library.moduleCount < 1 || library.moduleCount > grid::kMaxModules)
        return fail("organism", "\"organism\" needs \"name\", a 64-digit \"hash\" and \"modules\" 1.."
                                    + std::to_string(grid::kMaxModules));

    const QJsonObject provenance = root.value(QStringLiteral("provenance")).toObject();
    if (auto bad = unknownKey(provenance, "provenance", {"tool", "method", "seed", "settings", "true_evaluations"}))
        return *bad;
    library.provenance.tool = provenance.value(QStringLiteral("tool")).toString().toStdString();
    library.provenance.method = provenance.value(QStringLiteral("method")).toString().toStdString();
    library.provenance.settings = provenance.value(QStringLiteral("settings")).toString().toStdString();
    if (provenance.contains(QStringLiteral("seed"))) {
        bool ok = false;
        const qulonglong seed = provenance.value(QStringLiteral("seed")).toString().toULongLong(&ok);
        if (!ok)
            return fail("provenance.seed", "provenance.seed must be a whole number >= 0, written as a string");
        library.provenance.seed = seed;
    }
    if (provenance.contains(QStringLiteral("true_evaluations"))) {
        const double count = provenance.value(QStringLiteral("true_evaluations")).toDouble(-1);
        if (!(count >= 0 && count <= 9007199254740992.0) || count != std::floor(count))
            return fail("provenance.true_evaluations", "provenance.true_evaluations must be a whole number >= 0");
        library.provenance.trueEvaluations = static_cast<long long>(count);
    }

    // A gait of the library: a gait file's content, for this library's robot.
    auto readGait = [&](const QJsonValue &value, const std::string &path) -> Result<Gait> {
        if (!value.isObject())
            return fail(path, path + " must be a gait (a JSON object as in a gait file)");
        const QByteArray text = QJsonDocument(value.toObject()).toJson(QJsonDocument::Compact);
        Result<Gait> gait = gaitFromJson(std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
                                         fileName);
        if (!gait)
            return fail(path, path + ": " + gait.error().message);
        if (gait->organismHash != library.organismHash || gait->moduleCount != library.moduleCount)
            return fail(path, path + " was made for robot '" + gait->organismName + "' ("
                                  + std::to_string(gait->moduleCount) + " modules, hash "
                                  + gait->organismHash.substr(0, 12) + "), not for the library's '"
                                  + library.organismName + "' (" + std::to_string(library.moduleCount)
                                  + " modules, hash " + library.organismHash.substr(0, 12) + ")");
        return gait;
    };

    const QJsonValue entriesValue = root.value(QStringLiteral("entries"));
    if (!entriesValue.isArray())
        return fail("entries", "\"entries\" must be a list of {\"scenario\", \"gait\"}");
    const QJsonArray entries = entriesValue.toArray();
    std::map<std::string, std::size_t> seen; // canonical scenario text -> entry index
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const std::string path = "entries[" + std::to_string(i) + "]";
        if (!entries.at(i).isObject())
            return fail(path, path + " must be an object {\"scenario\", \"gait\"}");
        const QJsonObject object = entries.at(i).toObject();
        if (auto bad = unknownKey(object, path, {"scenario", "gait", "healthy_fitness", "robust_fitness"}))
            return *bad;
        GaitLibraryEntry entry;
        const QJsonValue scenarioValue = object.value(QStringLiteral("scenario"));
        if (!scenarioValue.isString())
            return fail(path, path + ".scenario must be a failure scenario text (\"\" for the healthy robot)");
        auto scenario = FailureScenario::parse(scenarioValue.toString().toStdString(), library.moduleCount);
        if (!scenario)
            return fail(path + ".scenario", path + ".scenario: " + scenario.error().message);
        entry.scenario = std::move(*scenario);
        const std::string canonical = entry.scenario.toString();
        if (const auto it = seen.find(canonical); it != seen.end())
            return fail(path + ".scenario", path + ": scenario \"" + canonical + "\" is already entries["
                                                + std::to_string(it->second) + "]'s");
        seen.emplace(canonical, static_cast<std::size_t>(i));
        Result<Gait> gait = readGait(object.value(QStringLiteral("gait")), path + ".gait");
        if (!gait)
            return gait.error();
        entry.gait = std::move(*gait);
        for (const auto &[key, slot] : {std::pair{"healthy_fitness", &entry.healthyFitness},
                                        std::pair{"robust_fitness", &entry.robustFitness}}) {
            const QJsonValue v = object.value(QLatin1String(key));
            if (v.isUndefined() || v.isNull())
                continue;
            if (!v.isDouble())
                return fail(path + "." + key, path + "." + key + " must be a number");
            *slot = v.toDouble();
        }
        library.entries.push_back(std::move(entry));
    }
    if (root.contains(QStringLiteral("robust"))) {
        Result<Gait> robust = readGait(root.value(QStringLiteral("robust")), "robust");
        if (!robust)
            return robust.error();
        library.robust = std::move(*robust);
    }
    return library;
}

Result<GaitLibrary> loadGaitLibraryFile(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kGaitLibrary);
    if (!bytes)
        return bytes.error();
    return gaitLibraryFromJson(std::string_view(bytes->constData(), static_cast<std::size_t>(bytes->size())), path);
}

Result<void> saveGaitLibraryFile(const GaitLibrary &library, const std::string &path)
{
    return writeFileAtomically(QString::fromStdString(path), QByteArray::fromStdString(gaitLibraryToJson(library)));
}

} // namespace loco
