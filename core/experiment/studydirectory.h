// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "runresult.h"
#include "result.h"
#include "study.h"

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace loco {

// The study directory (docs/experiments.md): study.json, runs/<id>/{run.json,
// history.csv, best.json, failures.csv} and the runs.csv index. Every file is
// written atomically and run.json last, so its presence means "finished".
class StudyDirectory final
{
public:
    // Starts a study in `dir` (made if missing); refuses one that holds a study already.
    static Result<StudyDirectory> create(const QString &dir, const Study &study);
    // Reopens the study in `dir`; refuses when its study.json is another spec
    // or a finished run was made from a robot file that has changed since.
    static Result<StudyDirectory> resume(const QString &dir, const Study &study);

    const QString &path() const { return m_dir; }
    bool isFinished(std::size_t index) const { return m_rows[index].has_value(); }
    std::size_t finishedCount() const;

    // Writes a finished run's files and then rewrites runs.csv.
    Result<void> write(const RunResult &result);

    static std::string indexHeader();

private:
    StudyDirectory(QString dir, const Study &study);
    Result<void> writeIndex() const;

    QString m_dir;
    std::vector<std::string> m_ids;
    std::vector<std::optional<std::string>> m_rows; // runs.csv row of each planned run, when finished
};

} // namespace loco
