// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait.h"
#include "result.h"
#include "sim/failurescenario.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// One gait of a library: the gait optimised for one failure scenario
// (healthy: an empty scenario).
struct GaitLibraryEntry
{
    FailureScenario scenario;
    Gait gait;                           // its fitness: under its own scenario
    // Under this scenario: the library's healthy gait and its robust gait
    // (what the failure map shows beside the entry's own).
    std::optional<double> healthyFitness;
    std::optional<double> robustFitness;
};

// A gait for every failure scenario of one organism (docs/gait-library.md):
// the robot plays the entry of the scenario it diagnoses, and the robust
// gait (thesis 4.3.3) when no entry matches. Stored as JSON.
struct GaitLibrary
{
    static constexpr int kFormatVersion = 1;

    std::string organismName;
    std::string organismHash;            // Organism::contentHash()
    int moduleCount = 0;
    std::vector<GaitLibraryEntry> entries; // the healthy entry first when there is one
    std::optional<Gait> robust;          // trained on all the library's scenarios
    Provenance provenance;               // tool, method, seed, settings (modes, budget per scenario)

    // The entry for exactly `scenario`, or nullptr.
    const GaitLibraryEntry *find(const FailureScenario &scenario) const
    {
        for (const GaitLibraryEntry &e : entries)
            if (e.scenario == scenario)
                return &e;
        return nullptr;
    }
};

std::string gaitLibraryToJson(const GaitLibrary &library);
// Errors carry `fileName` and, for malformed JSON, the line and column.
Result<GaitLibrary> gaitLibraryFromJson(std::string_view json, const std::string &fileName);
// Reads with readBoundedFile and parses; writes atomically.
Result<GaitLibrary> loadGaitLibraryFile(const std::string &path);
Result<void> saveGaitLibraryFile(const GaitLibrary &library, const std::string &path);

} // namespace loco
