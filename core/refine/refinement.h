// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "parameterset.h"
#include "refinementrecord.h"
#include "trialoptimizer.h"

#include "gait/gait.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace loco {

struct RefineSettings
{
    RefineMethod method = RefineMethod::Cmaes;
    // The defaults are the measured choice (docs/refinement.md).
    ParameterSetKind parameters = ParameterSetKind::SharedFrequency;
    int trials = 20;            // the start's own trial included
    double step = 0.1;          // fraction of each range (TrialSearchSettings::step)
    std::uint64_t seed = 1;
};

// A gait refined on a robot, one trial at a time: trial 0 runs the start
// gait as it is (its fitness on this robot is the mark to beat), then the
// method proposes the rest. The caller runs each trial wherever the robot
// is and reports what it measured; the same settings, start gait and
// reported fitnesses give the same candidates.
class Refinement final
{
public:
    // The gait's parameter count fits its CPG (gait files are checked).
    Refinement(const Gait &start, const RefineSettings &settings);

    // The gait parameters of the next trial; nullopt when done. Again before
    // report(): the same parameters.
    std::optional<std::vector<double>> next();
    void report(double fitness, const Motion &motion = {});
    // Answers the first trials from a record instead of running them: each
    // recorded trial must be the candidate this refinement asks for (same
    // method, seed, start and answers), else the error names the trial.
    Result<void> replay(const std::vector<RecordedTrial> &trials, const std::string &recordFile);

    const RefineSettings &settings() const { return m_settings; }
    int trialsDone() const { return static_cast<int>(m_fitness.size()); }
    const std::vector<double> &fitnessHistory() const { return m_fitness; }
    int bestTrial() const { return m_best; }   // -1 before the first report
    std::optional<double> bestFitness() const;
    const std::vector<double> &bestParameters() const { return m_bestParameters; }

    // What its record's header says (robot and trial length are the caller's).
    RefinementHeader header(const std::string &robot, double seconds) const;
    // The start gait with the best trial's parameters and the refinement
    // block; its simulated fitness no longer holds, so it has none (nor the
    // failure training or physics ranges that fitness was measured under).
    Gait refinedGait(const std::string &robot, double seconds) const;

    // SHA-256 (hex) of a gait's file text: which gait a refinement started from.
    static std::string gaitHash(const Gait &gait);

private:
    Gait m_start;
    RefineSettings m_settings;
    ParameterSet m_set;
    std::unique_ptr<TrialOptimizer> m_optimizer;
    std::optional<std::vector<double>> m_pending;
    std::vector<double> m_fitness;
    std::vector<double> m_dx;
    int m_best = -1;
    std::vector<double> m_bestParameters;
};

} // namespace loco
