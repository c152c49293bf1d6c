// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "sim/failurescenario.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace loco {

// How a gait is trained to survive failures (thesis 4.3.3 and 5.1).
struct FailureTraining
{
    enum class Mode { None, Scenarios, All, Random, Worst };
    enum class Aggregate { Sum, Mean, Min };

    Mode mode = Mode::None;
    int maxFailed = 1;           // K: at most this many modules stuck at 0
    int count = 2;               // N: scenarios per iteration (random, worst)
    int worstPeriod = 10;        // worst: iterations between re-ranking the scenarios
    Aggregate aggregate = Aggregate::Sum; // thesis: the sum over scenarios
    std::vector<FailureScenario> scenarios; // scenarios: the listed ones
    std::string scenarioFile;    // where they came from, for the record

    // "none", "all:K", "random:K:N", "worst:K:N", "scenarios:FILE"; a
    // scenarios file is a JSON list of scenario strings ("2:stuck=0,4:limp"),
    // read here (readBoundedFile, files::kScenarios). Errors name the file,
    // or "--failures" for the text itself.
    static Result<FailureTraining> parse(std::string_view text, int moduleCount);
    std::string toString() const;
};

std::string_view aggregateName(FailureTraining::Aggregate a);
std::optional<FailureTraining::Aggregate> aggregateFromName(std::string_view name);

// Every scenario with at most `maxFailed` modules stuck at 0, healthy first,
// then by number of failures and module ids: Σ_{i≤K} C(m, i) of them (Eq. 2.2
// with one defect type).
std::vector<FailureScenario> stuckCombinations(int moduleCount, int maxFailed);

double aggregateFitness(FailureTraining::Aggregate a, const std::vector<double> &values);

} // namespace loco
