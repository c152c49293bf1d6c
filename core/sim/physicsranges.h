// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "sim/simconfig.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonObject>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// One SimConfig field trained across: its key as gaits record it, and the
// closed interval [low, high] its draws come from.
struct PhysicsRange
{
    std::string field;
    double low = 0;
    double high = 0;
    bool operator==(const PhysicsRange &) const = default;
};

// What a physics-ranges file says (docs/physics-ranges.md): the fields a
// robot may differ in from the simulator, how many physics to draw from
// them, and how a candidate's fitness over those physics combines. The
// physics themselves are drawn per run from its seed (draw()).
struct PhysicsRanges
{
    enum class Distribution { Uniform, LogUniform };
    enum class Aggregate { Mean, Worst };

    std::vector<PhysicsRange> ranges; // in simConfigFields() order, each field at most once
    int samples = 4;                  // k: physics drawn per run
    Distribution distribution = Distribution::Uniform;
    Aggregate aggregate = Aggregate::Mean;

    static constexpr int kMaxSamples = 64;

    // The k physics: `base` with every ranged field drawn from its interval,
    // from a stream of its own seeded by `seed` (failure sampling does not
    // move when ranges are added). Same seed, same draws.
    std::vector<SimConfig> draw(const SimConfig &base, std::uint64_t seed) const;
    // The fitness over the drawn physics: their mean, or the lowest.
    double combine(const std::vector<double> &values) const;

    // The file's content, canonical (what results, projects and requests record).
    QJsonObject toJson() const;
    // From a JSON object of that form (a request, a project, a study spec,
    // a gait). An error of no file whose message names the key:
    // "friction: [0.5, 20] leaves the field's range [0, 10]".
    static Result<PhysicsRanges> fromJson(const QJsonObject &object);
    // A ranges file's bytes; errors carry `fileName` and the line and column
    // of the key (or of the JSON syntax error).
    static Result<PhysicsRanges> parse(const QByteArray &bytes, const std::string &fileName);

    bool operator==(const PhysicsRanges &) const = default;
};

std::string_view distributionName(PhysicsRanges::Distribution d);
std::string_view rangesAggregateName(PhysicsRanges::Aggregate a);
std::optional<PhysicsRanges::Aggregate> rangesAggregateFromName(std::string_view name);

// Reads with readBoundedFile (files::kSimConfig) and parses.
Result<PhysicsRanges> loadPhysicsRangesFile(const std::string &path);

// The ranged fields of each drawn physics, [{"friction": 0.73, ...}, ...]:
// the rest of every draw is the base physics a result records beside it.
QJsonArray drawnPhysicsToJson(const PhysicsRanges &ranges, const std::vector<SimConfig> &drawn);
// The drawn physics back from that list on top of `base`; an error of no
// file for a list that does not fit the ranges.
Result<std::vector<SimConfig>> drawnPhysicsFromJson(const PhysicsRanges &ranges, const QJsonArray &list,
                                                    const SimConfig &base);

} // namespace loco
