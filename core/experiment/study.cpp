// SPDX-License-Identifier: GPL-3.0-or-later
#include "study.h"

#include "runexecution.h"

#include "optim/failuretraining.h"
#include "organism/gridfile.h"
#include "boundedfile.h"

#include <QDir>
#include <QFileInfo>

#include <set>

namespace loco {

namespace {

// Where a spec's robot entry lives: the path itself relative to the spec's
// folder, or robots/ENTRY(.grid) in that folder or one of the four above it
// (specs ship in experiments/ and experiments/quick/ beside robots/), or in
// the current folder (a spec kept elsewhere, run from the project).
std::optional<QString> resolveRobot(const QString &entry, const QString &specDir)
{
    const bool hasSuffix = entry.endsWith(QLatin1String(".grid"));
    QStringList candidates;
    const auto addCandidates = [&](const QDir &dir, const QString &prefix) {
        candidates.append(dir.filePath(prefix + entry));
        if (!hasSuffix)
            candidates.append(dir.filePath(prefix + entry + QStringLiteral(".grid")));
    };
    addCandidates(QDir(specDir), QString());
    QDir dir(specDir);
    for (int up = 0; up < 5; ++up) {
        addCandidates(dir, QStringLiteral("robots/"));
        if (!dir.cdUp())
            break;
    }
    addCandidates(QDir::current(), QStringLiteral("robots/"));
    for (const QString &c : candidates) {
        if (QFileInfo(c).isFile())
            return QDir::cleanPath(c);
    }
    return std::nullopt;
}

} // namespace

Result<Study, Errors> Study::load(const std::string &specPath)
{
    const Result<QByteArray> bytes = readBoundedFile(specPath, files::kExperimentSpec);
    if (!bytes)
        return Errors{bytes.error()};
    return fromBytes(*bytes, specPath, QFileInfo(QString::fromStdString(specPath)).absolutePath().toStdString());
}

Result<Study, Errors> Study::fromBytes(const QByteArray &bytes, const std::string &specFile, const std::string &specDir)
{
    auto spec = parseExperimentSpec(bytes, specFile);
    if (!spec)
        return Errors{spec.error()};
    Errors errors;
    Study study;
    study.m_spec = std::move(*spec);
    study.m_bytes = bytes;
    std::vector<std::string> names;
    for (const std::string &entry : study.m_spec.robots) {
        const auto path = resolveRobot(QString::fromStdString(entry), QString::fromStdString(specDir));
        if (!path) {
            errors.push_back(Error{specFile, 0, 0, "robot \"" + entry + "\" not found (looked beside the spec, in robots/ of its folder and the four above it, and in robots/ of the current folder)"});
            continue;
        }
        GridParseResult parsed = loadGridFile(path->toStdString());
        if (!parsed.ok()) {
            errors.insert(errors.end(), parsed.errors.begin(), parsed.errors.end());
            continue;
        }
        study.m_robotPaths.push_back(path->toStdString());
        study.m_organisms.push_back(std::move(parsed.organism));
        names.push_back(QFileInfo(*path).completeBaseName().toStdString());
    }
    if (!errors.empty())
        return errors;
    if (std::set<std::string>(names.begin(), names.end()).size() != names.size())
        return Errors{Error{specFile, 0, 0, "two robots have the same file name; run ids need distinct names"}};
    for (const SettingAxis &axis : study.m_spec.settings) {
        if (axis.name != "failures")
            continue;
        for (const SettingValue &v : axis.values) {
            for (std::size_t r = 0; r < names.size(); ++r) {
                if (const auto t = FailureTraining::parse(v.text, study.m_organisms[r].moduleCount()); !t)
                    return Errors{Error{specFile, 0, 0, "failures \"" + v.text + "\" does not fit robot " + names[r]
                                                            + ": " + t.error().message}};
            }
        }
    }
    for (std::size_t r = 0; r < names.size(); ++r) {
        if (study.m_spec.maxFailed > study.m_organisms[r].moduleCount())
            return Errors{Error{specFile, 0, 0, "max_failed " + std::to_string(study.m_spec.maxFailed)
                                                    + " exceeds the module count of robot " + names[r]}};
    }
    study.m_runs = enumerateRuns(study.m_spec, names);
    std::set<std::string> ids;
    for (const PlannedRun &run : study.m_runs) {
        if (!ids.insert(run.id).second)
            return Errors{Error{specFile, 0, 0, "two runs get the same id " + run.id + "; make the setting values distinct"}};
    }
    // A combination no run can make (mirror sharing on a robot without
    // mirrored modules, say) is refused now, not hours into the study.
    for (const PlannedRun &run : study.m_runs) {
        if (const auto problem = runRequest(study, run).problem(study.m_organisms[static_cast<std::size_t>(run.robot)]);
            !problem)
            return Errors{Error{specFile, 0, 0, "run " + run.id + ": " + problem.error().text().toStdString()}};
    }
    return study;
}

} // namespace loco
