// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "fitness/task.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// One value of a swept setting: its JSON value (as written in run.json) and
// its canonical text (used in run ids, groups and seeds).
struct SettingValue
{
    QJsonValue json;
    std::string text;
    bool operator==(const SettingValue &o) const { return text == o.text; }
};

// A swept setting and its values, in the order the spec lists them.
struct SettingAxis
{
    std::string name;
    std::vector<SettingValue> values;
};

// A study as the spec file describes it (docs/experiments.md): robots × CPG
// kinds × methods × a grid of settings × repeats, with one budget.
struct ExperimentSpec
{
    enum class Kind { Sweep, Comparison, Failures };

    std::string name;
    Kind kind = Kind::Comparison;
    std::string description;
    std::uint64_t baseSeed = 1;
    int repeats = 1;
    std::vector<std::string> robots;       // as written in the spec
    std::vector<std::string> cpgs;         // "sine", "nonlinear", "fb-nonlinear"
    std::vector<std::string> methods;      // "pso", "fe-pso", ...
    int iterations = 0;                    // budget: one of these is set
    long long evaluations = 0;
    double seconds = 10.0;                 // simulated seconds per evaluation
    SimConfig sim;                         // "sim": the physics of every run
    std::optional<PhysicsRanges> simRanges; // "sim_ranges": every run trains across these (docs/physics-ranges.md)
    FitnessWeights weights;                // "weights": Eq. 4.1's a and b
    std::optional<int> threads;
    std::vector<SettingAxis> settings;
    std::vector<std::pair<std::string, SettingValue>> baseline;
    int maxFailed = 0;                     // failure studies: failures.csv up to this many
    std::vector<double> targets;           // comparisons: fitness values to reach
    QJsonObject json;                      // the spec as given
};

// Settings a spec may sweep, besides "sim.<key>" for every SimConfig key
// (as gaits record them: "sim.friction", "sim.torque_limit", ...) and
// "weights.a", "weights.b".
inline constexpr const char *kSettingNames[] = {"r_min", "vmax", "failures", "aggregate", "task", "starts", "sharing"};

std::string_view experimentKindName(ExperimentSpec::Kind kind);

// Parses and checks a spec; `file` names it in errors, which carry the line
// and column of the malformed JSON or of the offending key.
Result<ExperimentSpec> parseExperimentSpec(const QByteArray &bytes, const std::string &file);

// The canonical text of a setting value: shortest round-trip numbers, strings as they are.
std::string settingText(const QJsonValue &value);

} // namespace loco
