// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotprofile.h"

#include "boundedfile.h"
#include "textposition.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <map>

namespace loco {

namespace {

constexpr ProfileKey kEffectKeys[] = {
    {"latency_ms", 0, 1000, false, "ms"},
    {"backlash_rad", 0, 0.5, false, "rad"},
    {"deadband_rad", 0, 0.5, false, "rad"},
    {"angle_noise_rad", 0, 0.5, false, "rad"},
    {"encoder_step_rad", 0, 0.5, false, "rad"},
    {"servo_kv", 0, 1000, true, "N·m·s/rad"},
    {"seed", 0, 9007199254740992.0, false, ""}, // 2^53: every integer a JSON number holds exactly
};
constexpr const char *kScaleKeys[] = {"gain_scale", "torque_scale", "mass_scale"};
constexpr double kScaleLower = 0, kScaleUpper = 10; // (0, 10]


std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string rangeText(double lower, double upper, bool lowerOpen, const char *unit)
{
    std::string text = std::string(lowerOpen ? "(" : "[") + number(lower) + ", " + number(upper) + "]";
    if (*unit)
        text += std::string(" ") + unit;
    return text;
}

bool inside(double v, double lower, double upper, bool lowerOpen)
{
    return std::isfinite(v) && (lowerOpen ? v > lower : v >= lower) && v <= upper;
}

std::string knownKeys()
{
    std::string list = "$schema, name, description";
    for (const SimConfigField &f : simConfigFields())
        list += std::string(", ") + f.name;
    for (const char *k : kScaleKeys)
        list += std::string(", ") + k;
    for (const ProfileKey &k : kEffectKeys)
        list += std::string(", ") + k.name;
    return list;
}

class ProfileReader
{
public:
    ProfileReader(const QByteArray &bytes, const std::string &file, int moduleCount)
        : m_bytes(bytes), m_file(file), m_moduleCount(moduleCount)
    {
    }

    Result<RobotProfile> read()
    {
        QJsonParseError parseError;
        const QJsonDocument doc = QJsonDocument::fromJson(m_bytes, &parseError);
        if (parseError.error != QJsonParseError::NoError) {
            const auto [line, column] = lineColumnAt(m_bytes, parseError.offset);
            return Error{m_file, line, column, "malformed JSON: " + parseError.errorString().toStdString()};
        }
        if (!doc.isObject())
            return Error{m_file, 1, 1, "expected a JSON object of profile keys (docs/robot-profile.md)"};
        const QJsonObject object = doc.object();
        RobotProfile profile;
        profile.name = QFileInfo(QString::fromStdString(m_file)).completeBaseName().toStdString();
        std::map<QString, qsizetype> seen;
        for (const auto &[key, offset] : topLevelJsonKeys(m_bytes)) {
            if (seen.count(key))
                return at(offset, "\"" + key.toStdString() + "\" is given twice");
            seen[key] = offset;
            if (auto read = readKey(profile, key, object.value(key), offset); !read)
                return read.error();
        }
        if (profile.config.maxHeight <= profile.config.minHeight) {
            const auto it = seen.count(QStringLiteral("max_height")) ? seen.find(QStringLiteral("max_height"))
                                                                    : seen.find(QStringLiteral("min_height"));
            return at(it->second, "max_height must be above min_height");
        }
        return profile;
    }

private:
    Error at(qsizetype offset, const std::string &message) const
    {
        const auto [line, column] = lineColumnAt(m_bytes, offset);
        return Error{m_file, line, column, message};
    }

    Result<void> readKey(RobotProfile &profile, const QString &key, const QJsonValue &value, qsizetype offset)
    {
        const std::string name = key.toStdString();
        if (key == QLatin1String("$schema")) { // an editor's pointer to docs/robot-profile.schema.json
            if (!value.isString())
                return at(offset, "$schema must be a string");
            return success();
        }
        if (key == QLatin1String("name") || key == QLatin1String("description")) {
            if (!value.isString())
                return at(offset, name + " must be a string");
            (key == QLatin1String("name") ? profile.name : profile.description) = value.toString().toStdString();
            return success();
        }
        if (const SimConfigField *field = simConfigField(name)) {
            if (!value.isDouble())
                return at(offset, name + " must be a number");
            if (auto checked = checkFieldValue(*field, value.toDouble()); !checked)
                return at(offset, name + " " + checked.error().message);
            setFieldValue(profile.config, *field, value.toDouble());
            profile.simFields.push_back(name);
            return success();
        }
        for (const char *scaleKey : kScaleKeys) {
            if (name == scaleKey)
                return readScales(profile, name, value, offset);
        }
        for (const ProfileKey &k : kEffectKeys) {
            if (name != k.name)
                continue;
            const double v = value.toDouble();
            if (!value.isDouble())
                return at(offset, name + " must be a number");
            const bool integer = name == "seed";
            if (!inside(v, k.lower, k.upper, k.lowerOpen) || (integer && v != std::floor(v)))
                return at(offset, name + " must be " + (integer ? "an integer " : "") + "in "
                                      + rangeText(k.lower, k.upper, k.lowerOpen, k.unit) + ", got " + number(v));
            ServoEffects &e = profile.effects;
            if (name == "latency_ms")
                e.latencyMs = v;
            else if (name == "backlash_rad")
                e.backlashRad = v;
            else if (name == "deadband_rad")
                e.deadbandRad = v;
            else if (name == "angle_noise_rad")
                e.angleNoiseRad = v;
            else if (name == "encoder_step_rad")
                e.encoderStepRad = v;
            else if (name == "servo_kv")
                profile.servoKv = v;
            else
                e.seed = static_cast<std::uint64_t>(v);
            return success();
        }
        return at(offset, "unknown key \"" + name + "\"; expected one of " + knownKeys());
    }

    Result<void> readScales(RobotProfile &profile, const std::string &name, const QJsonValue &value, qsizetype offset)
    {
        if (!value.isArray())
            return at(offset, name + " must be a list of " + std::to_string(m_moduleCount)
                                  + " numbers, one per module");
        const QJsonArray list = value.toArray();
        if (list.size() != m_moduleCount)
            return at(offset, name + " has " + std::to_string(list.size()) + " values; the robot has "
                                  + std::to_string(m_moduleCount) + " modules");
        std::vector<double> scales;
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QJsonValue v = list.at(i);
            if (!v.isDouble() || !inside(v.toDouble(), kScaleLower, kScaleUpper, true))
                return at(offset, name + " of module " + std::to_string(i + 1) + " must be a number in "
                                      + rangeText(kScaleLower, kScaleUpper, true, ""));
            scales.push_back(v.toDouble());
        }
        (name == "gain_scale" ? profile.scales.gain : name == "torque_scale" ? profile.scales.torque
                                                                            : profile.scales.mass) = std::move(scales);
        return success();
    }

    const QByteArray &m_bytes;
    std::string m_file;
    int m_moduleCount;
};

} // namespace

std::span<const ProfileKey> profileEffectKeys()
{
    return kEffectKeys;
}

std::span<const char *const> profileScaleKeys()
{
    return kScaleKeys;
}

Result<RobotProfile> parseRobotProfile(const QByteArray &json, const std::string &file, int moduleCount)
{
    return ProfileReader(json, file, moduleCount).read();
}

Result<RobotProfile> loadRobotProfile(const std::string &path, int moduleCount)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kRobotProfile);
    if (!bytes)
        return bytes.error();
    return parseRobotProfile(*bytes, path, moduleCount);
}

} // namespace loco
