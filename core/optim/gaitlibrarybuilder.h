// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "evaluator.h"
#include "fitness/evaluation.h"
#include "fitness/task.h"
#include "gait/gaitlibrary.h"
#include "organism/organism.h"
#include "result.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// What a gait library is built from (docs/gait-library.md). Every gait is
// optimised with the default method (what `loco optimize` uses) for a
// budget of true evaluations.
struct LibrarySettings
{
    std::string failures = "single";     // "single": every single failure; "pairs": every pair too
    std::vector<ModuleFailure> modes{ModuleFailure{ModuleHealth::Stuck, 0.0}}; // the failure modes, each per module
    long long evaluationsPerScenario = 1000; // true evaluations for each scenario's gait
    // The robust gait's budget; 0: evaluationsPerScenario times the number
    // of scenarios it trains on, so it sees as many candidates as each
    // scenario's gait (each of its candidates runs under every scenario).
    long long robustEvaluations = 0;
    std::uint64_t seed = 1;
    CpgKind kind = CpgKind::Sine;
    Task task = Task::Forward;
    FitnessWeights weights;
    SimConfig sim;
    double seconds = 10.0;               // simulated seconds per evaluation

    long long robustBudget(std::size_t scenarioCount) const;
};

// Where a library build is: the scenario being optimised (the robust gait
// and the final scoring count as the last two), and that unit's own true
// evaluations done of its budget.
struct LibraryProgress
{
    int scenarioIndex = 0;
    int scenarioCount = 0;
    std::string scenario;                // its text; "healthy", "robust" or "scoring" for those units
    long long evaluationsDone = 0;
    long long evaluationsTotal = 0;
    double bestFitness = 0;
    // Set in the one call made when a scenario's gait (or the robust gait)
    // has just been finished: the library so far, to be kept by whoever
    // wants to resume (it holds no healthy/robust fitness yet).
    const GaitLibrary *finished = nullptr;
};

// "stuck=0,limp,weak=0.3": each a failure mode ("stuck" alone is stuck at
// 0). Errors are of no file (the caller names the option), column 1-based.
Result<std::vector<ModuleFailure>> parseFailureModes(std::string_view text);
std::string failureModesText(const std::vector<ModuleFailure> &modes);

// Checks settings for an organism; errors name the option (--failures,
// --modes, --evaluations, ...) as the file.
Result<void> checkLibrarySettings(const Organism &organism, const LibrarySettings &settings);

// The library's scenarios: healthy first, then every single failure (module
// order, then mode order), then with "pairs" every pair of modules in every
// combination of modes.
std::vector<FailureScenario> libraryScenarios(const Organism &organism, const LibrarySettings &settings);

// The seed of one scenario's run: from the library seed and the scenario's
// text alone, so a result does not depend on which scenarios were computed
// before it (resume, another order, another process).
std::uint64_t scenarioSeed(std::uint64_t librarySeed, std::string_view scenarioText);

// The settings text every library built with `settings` records in its
// provenance; a partial library resumes only under the same text.
std::string librarySettingsText(const Organism &organism, const LibrarySettings &settings);

// Whether `partial` (a library written while building) can continue with
// these settings: same robot and same settings text. Errors name `file`.
Result<void> checkResumable(const GaitLibrary &partial, const Organism &organism, const LibrarySettings &settings,
                            const std::string &file);

// Builds the library: one gait per scenario (the healthy one first), the
// robust gait (thesis 4.3.3: trained on every scenario, mean fitness), and
// per entry the healthy and robust gaits' fitness under its scenario.
// Bit-identical whatever the evaluator's thread count or spreader. `progress`
// is called after every iteration; returning false cancels (nullopt).
// Entries and the robust gait of `resumeFrom` that belong to this build are
// kept, not recomputed. Settings must pass checkLibrarySettings.
std::optional<GaitLibrary> buildGaitLibrary(const Organism &organism, const LibrarySettings &settings,
                                            Evaluator &evaluator,
                                            const std::function<bool(const LibraryProgress &)> &progress,
                                            const GaitLibrary *resumeFrom = nullptr);

} // namespace loco
