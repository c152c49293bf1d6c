// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "experimentspec.h"
#include "organism/organism.h"
#include "plannedrun.h"

#include <QByteArray>

#include <optional>
#include <string>
#include <vector>

namespace loco {

// A spec with its robots loaded and every run planned: what every process of
// a study (the single one, or each MPI rank) builds identically from the file.
class Study final
{
public:
    // Reads the spec file (readBoundedFile, files::kExperimentSpec), finds
    // its robots (relative to the spec's folder, or as robots/NAME[.grid] in
    // it or a folder above), checks each setting against each robot and
    // plans the runs. Errors are located; every robot's problems are listed.
    static Result<Study, Errors> load(const std::string &specPath);
    // The same from bytes; `specDir` is where relative robot paths start.
    static Result<Study, Errors> fromBytes(const QByteArray &bytes, const std::string &specFile,
                                           const std::string &specDir);

    const ExperimentSpec &spec() const { return m_spec; }
    const QByteArray &specBytes() const { return m_bytes; }
    const std::vector<Organism> &organisms() const { return m_organisms; }
    const std::vector<std::string> &robotPaths() const { return m_robotPaths; }
    const std::vector<PlannedRun> &runs() const { return m_runs; }

private:
    ExperimentSpec m_spec;
    QByteArray m_bytes;
    std::vector<std::string> m_robotPaths;   // resolved
    std::vector<Organism> m_organisms;       // one per spec robot
    std::vector<PlannedRun> m_runs;
};

} // namespace loco
