// SPDX-License-Identifier: GPL-3.0-or-later
#include "physicsranges.h"

#include "boundedfile.h"
#include "optim/random.h"
#include "textposition.h"

#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace loco {

namespace {

// The stream the physics are drawn from, apart from the optimizer's and the
// failure scenarios' (OptimizationRun), so adding ranges moves neither.
constexpr std::uint64_t kRangesStream = 0xD1B54A32D192ED03ull;

const char *const kOtherKeys[] = {"$schema", "description", "samples", "distribution", "aggregate"};

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string fieldRange(const SimConfigField &f)
{
    return std::string(f.lowerOpen ? "(" : "[") + number(f.lower) + ", " + number(f.upper) + "]";
}

std::string knownKeys()
{
    std::string list;
    for (const char *k : kOtherKeys)
        list += std::string(list.empty() ? "" : ", ") + k;
    for (const SimConfigField &f : simConfigFields())
        list += std::string(", ") + f.name;
    return list;
}

bool inField(const SimConfigField &f, double v)
{
    return checkFieldValue(f, v).ok();
}

// One top-level member into `out`, or the message of what is wrong with it.
// The file reader and fromJson share it, so a project or spec says exactly
// what a file would.
std::optional<std::string> readMember(PhysicsRanges &out, const QString &key, const QJsonValue &value)
{
    const std::string name = key.toStdString();
    if (key == QLatin1String("$schema") || key == QLatin1String("description"))
        return value.isString() ? std::nullopt : std::optional<std::string>(name + " must be a string");
    if (key == QLatin1String("samples")) {
        const double k = value.toDouble(-1);
        if (!value.isDouble() || k != std::floor(k) || k < 1 || k > PhysicsRanges::kMaxSamples)
            return "samples must be a whole number 1.." + std::to_string(PhysicsRanges::kMaxSamples);
        out.samples = static_cast<int>(k);
        return std::nullopt;
    }
    if (key == QLatin1String("distribution")) {
        const QString d = value.toString();
        if (d == QLatin1String("uniform"))
            out.distribution = PhysicsRanges::Distribution::Uniform;
        else if (d == QLatin1String("log-uniform"))
            out.distribution = PhysicsRanges::Distribution::LogUniform;
        else
            return "distribution must be \"uniform\" or \"log-uniform\"";
        return std::nullopt;
    }
    if (key == QLatin1String("aggregate")) {
        const auto a = rangesAggregateFromName(value.toString().toStdString());
        if (!value.isString() || !a)
            return "aggregate must be \"mean\" or \"worst\"";
        out.aggregate = *a;
        return std::nullopt;
    }
    const SimConfigField *f = simConfigField(name);
    if (!f)
        return "unknown key \"" + name + "\"; a ranges file has " + knownKeys();
    const QJsonArray pair = value.toArray();
    if (!value.isArray() || pair.size() != 2 || !pair.at(0).isDouble() || !pair.at(1).isDouble())
        return name + " must be an interval [low, high] of two numbers";
    const double low = pair.at(0).toDouble(), high = pair.at(1).toDouble();
    const std::string interval = "[" + number(low) + ", " + number(high) + "]";
    if (low > high)
        return name + ": " + interval + " is reversed; write [low, high]";
    if (!inField(*f, low) || !inField(*f, high))
        return name + ": " + interval + " leaves the field's range " + fieldRange(*f)
               + (f->intMember ? " (whole numbers)" : "");
    out.ranges.push_back({name, low, high});
    return std::nullopt;
}

// The fields in simConfigFields() order: draws do not depend on how a file
// or a JSON object orders its keys.
void sortRanges(PhysicsRanges &r)
{
    const auto rank = [](const PhysicsRange &x) {
        const auto fields = simConfigFields();
        return std::find_if(fields.begin(), fields.end(), [&](const SimConfigField &f) { return x.field == f.name; })
               - fields.begin();
    };
    std::stable_sort(r.ranges.begin(), r.ranges.end(),
                     [&](const PhysicsRange &a, const PhysicsRange &b) { return rank(a) < rank(b); });
}

// What is wrong with the whole (after every member read), or nothing.
std::optional<std::string> checkWhole(const PhysicsRanges &r)
{
    if (r.ranges.empty())
        return "no field has a range; give at least one, e.g. \"friction\": [0.5, 1.2]";
    if (r.distribution == PhysicsRanges::Distribution::LogUniform) {
        for (const PhysicsRange &x : r.ranges) {
            if (!(x.low > 0))
                return "log-uniform needs positive intervals; " + x.field + " starts at " + number(x.low);
        }
    }
    return std::nullopt;
}


double drawOne(Random &random, const SimConfigField &f, const PhysicsRange &r, PhysicsRanges::Distribution d)
{
    if (f.intMember) {
        // Whole numbers: each of low..high equally likely, whatever the distribution.
        const int lo = static_cast<int>(r.low), hi = static_cast<int>(r.high);
        return double(lo + random.index(hi - lo + 1));
    }
    if (r.low == r.high)
        return r.low;
    if (d == PhysicsRanges::Distribution::LogUniform)
        return std::exp(random.uniform(std::log(r.low), std::log(r.high)));
    return random.uniform(r.low, r.high);
}

} // namespace

std::string_view distributionName(PhysicsRanges::Distribution d)
{
    return d == PhysicsRanges::Distribution::LogUniform ? "log-uniform" : "uniform";
}

std::string_view rangesAggregateName(PhysicsRanges::Aggregate a)
{
    return a == PhysicsRanges::Aggregate::Worst ? "worst" : "mean";
}

std::optional<PhysicsRanges::Aggregate> rangesAggregateFromName(std::string_view name)
{
    if (name == "mean")
        return PhysicsRanges::Aggregate::Mean;
    if (name == "worst")
        return PhysicsRanges::Aggregate::Worst;
    return std::nullopt;
}

std::vector<SimConfig> PhysicsRanges::draw(const SimConfig &base, std::uint64_t seed) const
{
    Random random(seed ^ kRangesStream);
    std::vector<SimConfig> drawn(static_cast<std::size_t>(samples), base);
    for (SimConfig &config : drawn) {
        for (const PhysicsRange &r : ranges) {
            if (const SimConfigField *f = simConfigField(r.field))
                setFieldValue(config, *f, drawOne(random, *f, r, distribution));
        }
    }
    return drawn;
}

double PhysicsRanges::combine(const std::vector<double> &values) const
{
    if (values.empty())
        return 0.0;
    if (aggregate == Aggregate::Worst)
        return *std::min_element(values.begin(), values.end());
    double sum = 0;
    for (double v : values)
        sum += v;
    return sum / double(values.size());
}

QJsonObject PhysicsRanges::toJson() const
{
    QJsonObject o{
        {QStringLiteral("samples"), samples},
        {QStringLiteral("distribution"), QString::fromLatin1(distributionName(distribution).data())},
        {QStringLiteral("aggregate"), QString::fromLatin1(rangesAggregateName(aggregate).data())},
    };
    for (const PhysicsRange &r : ranges)
        o.insert(QString::fromStdString(r.field), QJsonArray{r.low, r.high});
    return o;
}

Result<PhysicsRanges> PhysicsRanges::fromJson(const QJsonObject &object)
{
    PhysicsRanges r;
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (auto wrong = readMember(r, it.key(), it.value()))
            return Error{{}, 0, 0, *wrong};
    }
    if (auto wrong = checkWhole(r))
        return Error{{}, 0, 0, *wrong};
    sortRanges(r);
    return r;
}

Result<PhysicsRanges> PhysicsRanges::parse(const QByteArray &bytes, const std::string &fileName)
{
    const auto at = [&](qsizetype offset, std::string message) {
        const auto [line, column] = lineColumnAt(bytes, offset);
        return Error{fileName, line, column, std::move(message)};
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return at(parseError.offset, "malformed JSON: " + parseError.errorString().toStdString());
    if (!doc.isObject())
        return Error{fileName, 1, 1, "expected a JSON object like {\"friction\": [0.5, 1.2], \"samples\": 4} "
                                     "(docs/physics-ranges.md)"};
    const QJsonObject object = doc.object();
    PhysicsRanges r;
    std::map<QString, qsizetype> seen;
    for (const auto &[key, offset] : topLevelJsonKeys(bytes)) {
        if (seen.count(key))
            return at(offset, "\"" + key.toStdString() + "\" is given twice");
        seen[key] = offset;
        if (auto wrong = readMember(r, key, object.value(key)))
            return at(offset, *wrong);
    }
    if (auto wrong = checkWhole(r)) {
        // A log-uniform problem is the distribution's; an empty file is the object's.
        const auto it = seen.find(QStringLiteral("distribution"));
        return at(r.ranges.empty() || it == seen.end() ? 0 : it->second, *wrong);
    }
    sortRanges(r);
    return r;
}

Result<PhysicsRanges> loadPhysicsRangesFile(const std::string &path)
{
    const Result<QByteArray> bytes = readBoundedFile(path, files::kSimConfig);
    if (!bytes)
        return bytes.error();
    return PhysicsRanges::parse(*bytes, path);
}

QJsonArray drawnPhysicsToJson(const PhysicsRanges &ranges, const std::vector<SimConfig> &drawn)
{
    QJsonArray list;
    for (const SimConfig &config : drawn) {
        QJsonObject one;
        for (const PhysicsRange &r : ranges.ranges) {
            if (const SimConfigField *f = simConfigField(r.field))
                one.insert(QString::fromStdString(r.field), fieldValue(config, *f));
        }
        list.append(one);
    }
    return list;
}

Result<std::vector<SimConfig>> drawnPhysicsFromJson(const PhysicsRanges &ranges, const QJsonArray &list,
                                                    const SimConfig &base)
{
    if (list.size() != ranges.samples)
        return Error{{}, 0, 0, "drawn lists " + std::to_string(list.size()) + " physics, samples is "
                                   + std::to_string(ranges.samples)};
    std::vector<SimConfig> drawn;
    for (qsizetype i = 0; i < list.size(); ++i) {
        SimConfig config = base;
        const QJsonObject one = list.at(i).toObject();
        for (const PhysicsRange &r : ranges.ranges) {
            const SimConfigField *f = simConfigField(r.field);
            const QJsonValue v = one.value(QString::fromStdString(r.field));
            if (!f || !v.isDouble() || !inField(*f, v.toDouble()))
                return Error{{}, 0, 0, "drawn[" + std::to_string(i) + "]." + r.field + " is missing or out of range"};
            setFieldValue(config, *f, v.toDouble());
        }
        drawn.push_back(config);
    }
    return drawn;
}

} // namespace loco
