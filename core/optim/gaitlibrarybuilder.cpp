// SPDX-License-Identifier: GPL-3.0-or-later
#include "gaitlibrarybuilder.h"

#include "bestgait.h"
#include "contract.h"
#include "defaultrequest.h"
#include "failurematrix.h"
#include "gait/simconfigjson.h"
#include "optimizationrequest.h"
#include "optimizationrun.h"

#include <QJsonDocument>

#include <cstdio>

namespace loco {

namespace {

// FNV-1a: a hash defined here, not by a standard library's std::hash, so
// seeds are the same on every machine and build.
std::uint64_t fnv1a(std::string_view text)
{
    std::uint64_t h = 14695981039346656037ull;
    for (const char c : text) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ull;
    }
    return h;
}

std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// The robust gait's seed comes from a text no scenario can have.
constexpr std::string_view kRobustKey = "robust";

std::string modeText(const ModuleFailure &mode)
{
    FailureScenario one;
    one.set(1, mode);
    return one.toString().substr(2); // "1:stuck=0" → "stuck=0"
}

std::string shownName(const FailureScenario &scenario)
{
    return scenario.isHealthy() ? std::string("healthy") : scenario.toString();
}

// The request `loco optimize` would make for one of the library's gaits:
// the default method with its default starts, mean over the scenarios.
OptimizationRequest requestFor(const LibrarySettings &s, std::uint64_t seed, long long budget,
                               std::optional<std::vector<FailureScenario>> scenarios)
{
    OptimizationRequest r = defaultMethodRequest(s.kind, s.task, s.weights, s.sim, s.seconds, seed, budget);
    r.aggregate = FailureTraining::Aggregate::Mean;
    r.scenarios = std::move(scenarios);
    r.scenarioSource = "library";
    return r;
}

} // namespace

long long LibrarySettings::robustBudget(std::size_t scenarioCount) const
{
    return robustEvaluations > 0 ? robustEvaluations : evaluationsPerScenario * static_cast<long long>(scenarioCount);
}

Result<std::vector<ModuleFailure>> parseFailureModes(std::string_view text)
{
    std::vector<ModuleFailure> modes;
    for (std::size_t pos = 0; pos <= text.size();) {
        const std::size_t end = std::min(text.find(',', pos), text.size());
        const std::string item(text.substr(pos, end - pos));
        const std::string state = item.substr(0, item.find('='));
        if (state != "stuck" && state != "limp" && state != "weak")
            return Error{"", 1, static_cast<int>(pos) + 1,
                         "unknown failure mode '" + item + "' (expected stuck[=ANGLE], limp or weak=FRACTION)"};
        auto parsed = FailureScenario::parse("1:" + item, 1);
        if (!parsed)
            return Error{"", 1, static_cast<int>(pos) + std::max(1, parsed.error().column - 2),
                         "'" + item + "': " + parsed.error().message};
        const ModuleFailure mode = parsed->failure(1);
        for (const ModuleFailure &m : modes)
            if (m == mode)
                return Error{"", 1, static_cast<int>(pos) + 1, "failure mode '" + item + "' is listed twice"};
        modes.push_back(mode);
        pos = end + 1;
    }
    return modes;
}

std::string failureModesText(const std::vector<ModuleFailure> &modes)
{
    std::string text;
    for (const ModuleFailure &mode : modes)
        text += (text.empty() ? "" : ",") + modeText(mode);
    return text;
}

Result<void> checkLibrarySettings(const Organism &organism, const LibrarySettings &settings)
{
    if (settings.failures != "single" && settings.failures != "pairs")
        return Error{"--failures", 0, 0, "must be single or pairs, not '" + settings.failures + "'"};
    if (settings.modes.empty())
        return Error{"--modes", 0, 0, "needs at least one failure mode"};
    for (const ModuleFailure &mode : settings.modes)
        if (mode.health == ModuleHealth::Healthy)
            return Error{"--modes", 0, 0, "'healthy' is not a failure mode"};
    if (settings.failures == "pairs" && organism.moduleCount() < 2)
        return Error{"--failures", 0, 0, "pairs needs a robot of at least 2 modules"};
    if (settings.evaluationsPerScenario < 1 || settings.evaluationsPerScenario > 1000000000)
        return Error{"--evaluations", 0, 0, "must be a whole number 1..1000000000"};
    if (settings.robustEvaluations < 0 || settings.robustEvaluations > 1000000000)
        return Error{"--robust-evaluations", 0, 0, "must be a whole number 1..1000000000 (0 in code: automatic)"};
    // A library is for a robot's memory and a person's map: thousands of
    // gaits are neither (10 modules, pairs, 3 modes: 436).
    constexpr std::size_t kMaxScenarios = 5000;
    if (const std::size_t n = libraryScenarios(organism, settings).size(); n > kMaxScenarios)
        return Error{"--failures", 0, 0, std::to_string(n) + " scenarios; a library holds at most "
                                             + std::to_string(kMaxScenarios) + " (fewer modes, or single)"};
    const OptimizationRequest r = requestFor(settings, settings.seed, settings.evaluationsPerScenario, std::nullopt);
    if (auto valid = r.validate(); !valid)
        return Error{"--" + valid.error().key, 0, 0, valid.error().message.toStdString()};
    return success();
}

std::vector<FailureScenario> libraryScenarios(const Organism &organism, const LibrarySettings &settings)
{
    const int m = organism.moduleCount();
    std::vector<FailureScenario> scenarios{FailureScenario()};
    for (int id = 1; id <= m; ++id) {
        for (const ModuleFailure &mode : settings.modes) {
            FailureScenario s;
            s.set(id, mode);
            scenarios.push_back(std::move(s));
        }
    }
    if (settings.failures != "pairs")
        return scenarios;
    for (int a = 1; a <= m; ++a)
        for (int b = a + 1; b <= m; ++b)
            for (const ModuleFailure &ma : settings.modes)
                for (const ModuleFailure &mb : settings.modes) {
                    FailureScenario s;
                    s.set(a, ma);
                    s.set(b, mb);
                    scenarios.push_back(std::move(s));
                }
    return scenarios;
}

std::uint64_t scenarioSeed(std::uint64_t librarySeed, std::string_view scenarioText)
{
    return splitmix64(librarySeed ^ splitmix64(fnv1a(scenarioText)));
}

std::string librarySettingsText(const Organism &organism, const LibrarySettings &settings)
{
    const std::size_t count = libraryScenarios(organism, settings).size();
    const QByteArray sim = QJsonDocument(simConfigToJson(settings.sim)).toJson(QJsonDocument::Compact);
    char weights[96];
    std::snprintf(weights, sizeof weights, " a=%.17g b=%.17g seconds=%.17g", settings.weights.a, settings.weights.b,
                  settings.seconds);
    const OptimizationRequest r = requestFor(settings, settings.seed, settings.evaluationsPerScenario, std::nullopt);
    return "failures=" + settings.failures + " modes=" + failureModesText(settings.modes)
           + " scenarios=" + std::to_string(count) + " evaluations_per_scenario="
           + std::to_string(settings.evaluationsPerScenario) + " robust_evaluations="
           + std::to_string(settings.robustBudget(count)) + " robust_aggregate=mean cpg="
           + std::string(cpgKindName(settings.kind)) + " method=" + r.method
           + " starts=" + (r.structuredStarts ? "structured" : "random") + " task=" + std::string(taskName(settings.task))
           + weights + " sim=" + sim.toStdString();
}

Result<void> checkResumable(const GaitLibrary &partial, const Organism &organism, const LibrarySettings &settings,
                            const std::string &file)
{
    if (partial.organismHash != organism.contentHash())
        return Error{file, 0, 0, "this partial library is for robot '" + partial.organismName + "' (hash "
                                     + partial.organismHash.substr(0, 12) + "), not for '" + organism.name() + "'"};
    const std::string wanted = librarySettingsText(organism, settings);
    if (partial.provenance.settings != wanted || partial.provenance.seed != settings.seed)
        return Error{file, 0, 0, "this partial library was built with other settings (" + partial.provenance.settings
                                     + ", seed " + std::to_string(partial.provenance.seed.value_or(0))
                                     + "); give the same options to continue it, or delete it to start again"};
    return success();
}

std::optional<GaitLibrary> buildGaitLibrary(const Organism &organism, const LibrarySettings &settings,
                                            Evaluator &evaluator,
                                            const std::function<bool(const LibraryProgress &)> &progress,
                                            const GaitLibrary *resumeFrom)
{
    const std::vector<FailureScenario> scenarios = libraryScenarios(organism, settings);
    const int units = static_cast<int>(scenarios.size()) + 2; // + the robust gait + scoring

    GaitLibrary library;
    library.organismName = organism.name();
    library.organismHash = organism.contentHash();
    library.moduleCount = organism.moduleCount();
    library.provenance.tool = std::string("loco ") + LOCO_VERSION;
    library.provenance.method = std::string(kDefaultMethod);
    library.provenance.seed = settings.seed;
    library.provenance.settings = librarySettingsText(organism, settings);

    auto kept = [&](const Gait &gait) { return gaitFitsOrganism(gait, organism) && gait.kind == settings.kind; };
    // A robust gait already made stays in every partial library written from here on.
    if (resumeFrom && resumeFrom->robust && kept(*resumeFrom->robust))
        library.robust = resumeFrom->robust;
    // One optimisation with its progress; nullopt when cancelled.
    auto optimise = [&](int index, const std::string &label, const OptimizationRequest &request) -> std::optional<Gait> {
        auto problem = request.problem(organism);
        if (!problem)
            contractViolation("a library's request is invalid (checkLibrarySettings not called?): "
                              + problem.error().text().toStdString());
        OptimizationRun run(std::move(*problem), request.method, request.seed, request.methodOptions());
        const bool done = run.run(evaluator, request.budget(), [&](const ProgressRecord &record) {
            return progress(LibraryProgress{index, units, label, record.trueEvaluations, request.evaluations,
                                            record.bestFitness, nullptr});
        });
        if (!done)
            return std::nullopt;
        return bestGait(run);
    };
    auto finished = [&](int index, const std::string &label, const Gait &gait) {
        return progress(LibraryProgress{index, units, label, gait.provenance.trueEvaluations.value_or(0),
                                        gait.provenance.trueEvaluations.value_or(0), gait.fitness.value_or(0),
                                        &library});
    };

    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const FailureScenario &scenario = scenarios[i];
        const int index = static_cast<int>(i);
        const GaitLibraryEntry *resumed = resumeFrom ? resumeFrom->find(scenario) : nullptr;
        if (resumed && kept(resumed->gait)) {
            library.entries.push_back(GaitLibraryEntry{scenario, resumed->gait, std::nullopt, std::nullopt});
            continue;
        }
        const std::string text = scenario.toString();
        std::optional<std::vector<FailureScenario>> training;
        if (!scenario.isHealthy())
            training = std::vector<FailureScenario>{scenario};
        const auto gait = optimise(index, shownName(scenario),
                                   requestFor(settings, scenarioSeed(settings.seed, text),
                                              settings.evaluationsPerScenario, training));
        if (!gait)
            return std::nullopt;
        GaitLibraryEntry entry{scenario, *gait, std::nullopt, std::nullopt};
        entry.gait.failures = scenario; // its fitness is under this scenario
        library.entries.push_back(std::move(entry));
        if (!finished(index, shownName(scenario), library.entries.back().gait))
            return std::nullopt;
    }

    const int robustIndex = static_cast<int>(scenarios.size());
    if (!library.robust) {
        const auto robust = optimise(robustIndex, std::string(kRobustKey),
                                     requestFor(settings, scenarioSeed(settings.seed, kRobustKey),
                                                settings.robustBudget(scenarios.size()), scenarios));
        if (!robust)
            return std::nullopt;
        library.robust = *robust;
        if (!finished(robustIndex, std::string(kRobustKey), *library.robust))
            return std::nullopt;
    }

    // What the failure map shows beside each entry: the healthy gait kept
    // and the robust gait, each under the entry's scenario.
    const int scoringIndex = robustIndex + 1;
    const long long scoringTotal = 2 * static_cast<long long>(scenarios.size());
    long long scored = 0;
    auto score = [&](const Gait &gait) {
        return fitnessUnderFailures(organism, gait, settings.seconds, scenarios, evaluator, [&](int done, int) {
            return progress(LibraryProgress{scoringIndex, units, "scoring", scored + done, scoringTotal, 0, nullptr});
        });
    };
    const auto healthy = score(library.entries.front().gait);
    if (!healthy)
        return std::nullopt;
    scored += static_cast<long long>(scenarios.size());
    const auto robust = score(*library.robust);
    if (!robust)
        return std::nullopt;
    long long evaluations = scoringTotal;
    for (std::size_t i = 0; i < library.entries.size(); ++i) {
        library.entries[i].healthyFitness = (*healthy)[i];
        library.entries[i].robustFitness = (*robust)[i];
        evaluations += library.entries[i].gait.provenance.trueEvaluations.value_or(0);
    }
    library.provenance.trueEvaluations = evaluations + library.robust->provenance.trueEvaluations.value_or(0);
    return library;
}

} // namespace loco
