// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "result.h"
#include "fitness/task.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"
#include "sim/physicsranges.h"
#include "sim/simconfig.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace loco {

// Who made a result and how: enough to make it again.
struct Provenance
{
    std::string tool;                    // "loco 0.1.0"
    std::string method;                  // "wave c=-3", "pso", ...
    std::optional<std::uint64_t> seed;
    std::string settings;                // the method's settings, as the method writes them
    std::optional<long long> trueEvaluations; // simulations the run spent (its budget), when it was a run
};

// How a gait was trained to survive failures (thesis 4.3.3): the scenarios
// its `fitness` aggregates over. A gait trained on the healthy robot alone
// has none.
struct TrainingRecord
{
    std::string failures;                // as requested: "all:1", "random:1:2", "scenarios:studio"
    std::string aggregate = "sum";       // how `fitness` combines them: "sum", "mean" or "min"
    // Every scenario it was trained on, healthy included when it was; for
    // random and worst training, the pool its scenarios were drawn from.
    std::vector<FailureScenario> scenarios;
    bool operator==(const TrainingRecord &) const = default;
};

// A gait: a CPG with its parameters, for one organism, with how it was
// scored. Stored as JSON (docs/gait-format.md).
struct Gait
{
    // 2: fitness counts distance in module lengths; 1 (still read): metres.
    static constexpr int kFormatVersion = 2;

    CpgKind kind = CpgKind::Sine;
    std::vector<double> parameters;      // in cpgParameterSpecs order
    std::string organismName;
    std::string organismHash;            // Organism::contentHash()
    int moduleCount = 0;
    Task task = Task::Forward;
    FitnessWeights weights;
    double duration = 10.0;              // s of gait the fitness was measured over
    SimConfig config;
    FailureScenario failures;            // the scenario it was scored under
    std::optional<TrainingRecord> training; // nullopt: trained on the healthy robot, or not recorded
    // Trained across physics ranges: the ranges and the k physics drawn from
    // them around `config`; `fitness` then combines those physics ("sim_ranges").
    std::optional<PhysicsRanges> simRanges;
    std::vector<SimConfig> drawnPhysics;
    std::optional<double> fitness;
    FitnessUnit fitnessUnit = FitnessUnit::ModuleLengths; // what `fitness` counts distance in
    Provenance provenance;
};

// A gait made for `organism` from parameters (fills name, hash, count).
Gait gaitFor(const Organism &organism, CpgKind kind, std::vector<double> parameters);

// For a gait whose recorded fitness is not in this version's unit: a note
// that says so, naming the file (for people to read; the gait works as is).
std::optional<std::string> fitnessUnitNote(const Gait &gait, const std::string &fileName);

// The true evaluations the run that made the gait spent: the recorded
// count, or for gaits written before it was recorded the
// "true_evaluations=N" their settings text carries; nullopt for gaits no
// run made (a hand-set wave).
std::optional<long long> trueEvaluationsOf(const Gait &gait);

std::string gaitToJson(const Gait &gait);
// Errors carry `fileName` and, for malformed JSON, the line and column.
Result<Gait> gaitFromJson(std::string_view json, const std::string &fileName);

// Reads with readBoundedFile (files::kGait) and parses.
Result<Gait> loadGaitFile(const std::string &path);
Result<void> saveGaitFile(const Gait &gait, const std::string &path); // atomic

// The one rule for "this gait fits this organism", used by the CLI, the
// robot and every view of the studio: the gait names the organism's content
// hash and holds exactly the parameters its CPG has for the organism's
// module count. A gait with an empty hash fits nothing: it does not say
// which robot it was made for, and a parameter count that happens to match
// is no evidence (gait files always carry a hash; only code builds gaits
// without one).
bool gaitFitsOrganism(const Gait &gait, const Organism &organism);

// Refuses a gait that does not fit (gaitFitsOrganism), naming both robots.
Result<void> checkGaitMatches(const Gait &gait, const Organism &organism, const std::string &gaitFile);

} // namespace loco
