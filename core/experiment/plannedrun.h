// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "experimentspec.h"

#include <cstdint>
#include <string>
#include <vector>

namespace loco {

// One run of a study: its coordinates, id, group and seed.
struct PlannedRun
{
    std::size_t index = 0;                 // position in the study's enumeration order
    int robot = 0;                         // index into the spec's robots
    std::string robotName;                 // the robot file's base name ("snake5")
    std::string cpg;
    std::string method;
    std::vector<std::pair<std::string, SettingValue>> settings; // swept settings, in the spec's order
    int repeat = 1;                        // 1-based
    std::string group;                     // coordinates without the repeat
    std::string id;                        // group plus "-repNN": a filesystem-safe slug
    std::uint64_t seed = 0;
};

// Every run of a spec: robots × CPGs × methods × settings grid × repeats,
// repeats innermost. `robotNames` are the base names of the spec's robots.
std::vector<PlannedRun> enumerateRuns(const ExperimentSpec &spec, const std::vector<std::string> &robotNames);

// The text a run's seed is derived from: every coordinate as name=value,
// sorted by name, so reordering a spec's lists changes no seed.
std::string canonicalCoordinates(const PlannedRun &run);

// First 8 bytes of SHA-256(canonical) XOR base_seed, kept to 53 bits so it is
// exact as a JSON number.
std::uint64_t deriveRunSeed(std::uint64_t baseSeed, const std::string &canonical);

// Replaces every character outside [A-Za-z0-9._=-] by '_'.
std::string slug(const std::string &text);

} // namespace loco
