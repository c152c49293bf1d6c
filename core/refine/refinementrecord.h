// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"
#include "result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace loco {

// What a refinement run is, as its record's first line says: a resumed run
// must match it exactly, or its candidates would not be the recorded ones.
struct RefinementHeader
{
    std::string method;
    std::uint64_t seed = 1;
    std::string parameterSet;
    double step = 0.1;
    int trials = 0;               // the budget, the start's trial included
    double seconds = 10.0;
    std::string robot;
    std::string startGaitHash;
    bool operator==(const RefinementHeader &) const = default;
};

// One trial as it happened.
struct RecordedTrial
{
    std::vector<double> parameters; // the gait's full parameter vector
    double fitness = 0;
    Motion motion;
    std::string time;               // UTC, ISO 8601, when it ended (for people)
};

// The refinement record (docs/refinement.md, "Record"): JSON Lines, the
// header first, then one line per trial appended and flushed as the trial
// ends, so a stopped run loses at most the trial under way.
class RefinementRecord final
{
public:
    // Starts a record at `path` (replacing what was there) with its header.
    static Result<RefinementRecord> create(const std::string &path, const RefinementHeader &header);
    // Reads a record to resume. A last line cut short (no newline: the run
    // stopped while writing it) is left out; any other fault is an error
    // with the file, line and column.
    static Result<RefinementRecord> load(const std::string &path);

    const RefinementHeader &header() const { return m_header; }
    const std::vector<RecordedTrial> &trials() const { return m_trials; }
    const std::string &path() const { return m_path; }

    // Appends one trial and flushes it to disk.
    Result<void> append(const RecordedTrial &trial);
    // Rewrites the file as `header` + the trials: after load() left out a
    // line cut short, and with a resumed run's budget.
    Result<void> rewrite(const RefinementHeader &header);

private:
    RefinementRecord(std::string path, RefinementHeader header) : m_path(std::move(path)), m_header(std::move(header)) {}

    std::string m_path;
    RefinementHeader m_header;
    std::vector<RecordedTrial> m_trials;
};

} // namespace loco
