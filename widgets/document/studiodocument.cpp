// SPDX-License-Identifier: GPL-3.0-or-later
#include "studiodocument.h"

#include "cpg/cpg.h"
#include "organism/gridvalidator.h"
#include "wavegait.h"

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

constexpr double kDefaultLoopSeconds = 10.0;

} // namespace

StudioDocument::StudioDocument(QObject *parent) : QObject(parent)
{
    revalidate();
}

GridCells StudioDocument::cellsOf(const Organism &organism)
{
    GridCells cells;
    for (const Module &m : organism.modules())
        cells[{m.row, m.col}] = m.orientation;
    return cells;
}

void StudioDocument::replace(Content content)
{
    m_undo.clear();
    m_fileName = std::move(content.fileName);
    m_cells = std::move(content.cells);
    m_name = std::move(content.name);
    m_description = std::move(content.description);
    m_failures = std::move(content.failures);
    revalidate(); // drops failures of modules the robot does not have
    m_gaits = std::move(content.gaits);
    m_currentGait = content.currentGait >= -1 && content.currentGait < static_cast<int>(m_gaits.size())
                        ? content.currentGait
                        : -1;
    m_settings = std::move(content.settings);
    m_runs = std::move(content.runs);
    m_results = std::move(content.results);
    // Simulated by another version: computed again (the robot's stays).
    for (auto it = m_results.begin(); it != m_results.end();) {
        if (it->second.tool != resultsTool()) {
            it->second.healthy.reset();
            it->second.scenarios.reset();
            it->second.tool.clear();
        }
        it = it->second.isEmpty() ? m_results.erase(it) : std::next(it);
    }
    m_library = std::move(content.library);
    m_shapeRun = std::move(content.shapeRun);
    m_undo.setClean();
    Q_EMIT fileNameChanged(m_fileName);
    Q_EMIT organismChanged();
    Q_EMIT failuresChanged();
    Q_EMIT gaitsChanged();
    Q_EMIT currentGaitChanged(m_currentGait);
    Q_EMIT settingsChanged();
    Q_EMIT runsChanged();
    Q_EMIT libraryChanged();
    Q_EMIT shapeRunChanged();
    Q_EMIT documentReplaced();
}

void StudioDocument::setGrid(const GridCells &cells, const QString &name, const QString &description)
{
    m_cells = cells;
    m_name = name;
    m_description = description;
    revalidate();
    Q_EMIT organismChanged();
}

void StudioDocument::applyCellEdit(const CellEdit &edit)
{
    const FailureScenario failuresBefore = m_failures;
    const OptimizerSettings settingsBefore = m_settings;
    m_cells = edit.cells;
    m_failures = edit.failures;
    m_settings.request.scenarios = edit.trainingScenarios;
    revalidate();
    Q_EMIT cellsEdited(edit.shift);
    Q_EMIT organismChanged();
    if (m_failures != failuresBefore)
        Q_EMIT failuresChanged();
    if (m_settings != settingsBefore)
        Q_EMIT settingsChanged();
}

void StudioDocument::setOrganism(const Organism &organism)
{
    setGrid(cellsOf(organism), QString::fromStdString(organism.name()), QString::fromStdString(organism.description()));
}

void StudioDocument::revalidate()
{
    std::vector<Module> modules;
    for (const auto &[cell, orientation] : m_cells)
        modules.push_back({0, cell.row, cell.col, orientation, cell.row + 1, cell.col + 1});
    Organism candidate(m_name.toStdString(), m_description.toStdString(), std::move(modules));
    m_errors = validateOrganism(candidate, m_fileName.isEmpty() ? std::string("untitled.grid") : m_fileName.toStdString());
    if (m_errors.empty())
        m_organism = std::move(candidate);
    else
        m_organism.reset();
    // Failures of modules that no longer exist are dropped.
    if (m_organism && !m_failures.isHealthy()) {
        FailureScenario kept;
        for (const auto &[id, f] : m_failures.failures())
            if (id <= m_organism->moduleCount())
                kept.set(id, f);
        m_failures = kept;
    }
}

void StudioDocument::setFailures(const FailureScenario &failures)
{
    if (failures == m_failures)
        return;
    m_failures = failures;
    Q_EMIT failuresChanged();
}

int StudioDocument::addGait(const NamedGait &gait)
{
    m_gaits.push_back(gait);
    Q_EMIT gaitsChanged();
    return static_cast<int>(m_gaits.size()) - 1;
}

void StudioDocument::insertGait(int index, const NamedGait &gait)
{
    index = std::clamp(index, 0, static_cast<int>(m_gaits.size()));
    m_gaits.insert(m_gaits.begin() + index, gait);
    const bool shifted = m_currentGait >= index;
    if (shifted)
        ++m_currentGait; // the same gait stays current
    Q_EMIT gaitsChanged();
    if (shifted)
        Q_EMIT currentGaitChanged(m_currentGait);
}

void StudioDocument::removeGait(int index)
{
    if (index < 0 || index >= static_cast<int>(m_gaits.size()))
        return;
    m_gaits.erase(m_gaits.begin() + index);
    // The same gait stays current; the removed one gives way to the one
    // that took its place (or the last), none when the list is empty.
    if (m_currentGait > index || m_currentGait >= static_cast<int>(m_gaits.size()))
        --m_currentGait;
    Q_EMIT gaitsChanged();
    Q_EMIT currentGaitChanged(m_currentGait);
}

void StudioDocument::renameGait(int index, const QString &name)
{
    if (index < 0 || index >= static_cast<int>(m_gaits.size()) || m_gaits[static_cast<std::size_t>(index)].name == name)
        return;
    m_gaits[static_cast<std::size_t>(index)].name = name;
    Q_EMIT gaitsChanged();
}

void StudioDocument::replaceGaits(std::vector<NamedGait> gaits)
{
    m_gaits = std::move(gaits);
    m_currentGait = m_gaits.empty() ? -1 : 0;
    Q_EMIT gaitsChanged();
    Q_EMIT currentGaitChanged(m_currentGait);
}

void StudioDocument::setCurrentGait(int index)
{
    if (index < -1 || index >= static_cast<int>(m_gaits.size()) || index == m_currentGait)
        return;
    m_currentGait = index;
    Q_EMIT currentGaitChanged(index);
}

bool StudioDocument::gaitFits(int index) const
{
    if (!m_organism || index < 0 || index >= static_cast<int>(m_gaits.size()))
        return false;
    return gaitFitsOrganism(m_gaits[static_cast<std::size_t>(index)].gait, *m_organism);
}

std::optional<NamedGait> StudioDocument::builtInWave() const
{
    if (!m_organism || m_organism->isEmpty())
        return std::nullopt;
    Gait wave = travellingWaveGait(*m_organism);
    wave.config = physics();
    wave.weights = m_settings.request.weights;
    wave.duration = kDefaultLoopSeconds;
    return NamedGait{builtInWaveName(), std::move(wave)};
}

std::optional<PlayedScene> StudioDocument::playedScene() const
{
    auto wave = builtInWave();
    if (!wave)
        return std::nullopt;
    PlayedScene scene;
    scene.organism = *m_organism;
    scene.failures = m_failures;
    scene.builtInWave = true;
    if (m_currentGait >= 0 && m_currentGait < static_cast<int>(m_gaits.size())) {
        const NamedGait &current = m_gaits[static_cast<std::size_t>(m_currentGait)];
        scene.builtInWave = !gaitFitsOrganism(current.gait, *m_organism);
        if (scene.builtInWave)
            scene.refused = current;
        else
            scene.gait = current;
    }
    if (scene.builtInWave)
        scene.gait = std::move(*wave);
    scene.config = scene.gait.gait.config;
    // A loop shorter than half a second would restart faster than it shows.
    const double duration = scene.gait.gait.duration;
    scene.duration = std::isfinite(duration) ? std::clamp(duration, 0.5, 3600.0) : kDefaultLoopSeconds;
    return scene;
}

void StudioDocument::setSettings(const OptimizerSettings &settings)
{
    if (settings == m_settings)
        return;
    m_settings = settings;
    Q_EMIT settingsChanged();
}

void StudioDocument::addRun(const RunRecord &run)
{
    m_runs.push_back(run);
    Q_EMIT runsChanged();
}

void StudioDocument::removeRun(int index)
{
    if (index < 0 || index >= static_cast<int>(m_runs.size()))
        return;
    m_runs.erase(m_runs.begin() + index);
    Q_EMIT runsChanged();
}

void StudioDocument::replaceRuns(std::vector<RunRecord> runs)
{
    m_runs = std::move(runs);
    Q_EMIT runsChanged();
}

const GaitResults *StudioDocument::results(const QByteArray &key) const
{
    const auto it = m_results.find(key);
    return it == m_results.end() ? nullptr : &it->second;
}

GaitResults &StudioDocument::simulatedResults(const QByteArray &key)
{
    GaitResults &results = m_results[key];
    if (results.tool != resultsTool()) {
        results.healthy.reset();
        results.scenarios.reset();
        results.tool = resultsTool();
    }
    return results;
}

void StudioDocument::setHealthyRun(const QByteArray &key, const HealthyRun &run)
{
    simulatedResults(key).healthy = run;
    Q_EMIT resultsChanged(key);
}

void StudioDocument::setScenarioFitness(const QByteArray &key, const ScenarioFitness &fitness)
{
    simulatedResults(key).scenarios = fitness;
    Q_EMIT resultsChanged(key);
}

void StudioDocument::setRangeSpread(const QByteArray &key, const RangeSpreadResult &spread)
{
    simulatedResults(key).spread = spread;
    Q_EMIT resultsChanged(key);
}

void StudioDocument::setRobotResult(const QByteArray &key, const std::optional<RobotResult> &result)
{
    auto it = m_results.find(key);
    if (it == m_results.end()) {
        if (!result)
            return;
        it = m_results.emplace(key, GaitResults()).first;
    }
    if (it->second.robot == result)
        return;
    it->second.robot = result;
    if (it->second.isEmpty())
        m_results.erase(it);
    Q_EMIT resultsChanged(key);
}

bool StudioDocument::libraryFits() const
{
    return m_library && m_organism && m_library->moduleCount == m_organism->moduleCount()
           && m_library->organismHash == m_organism->contentHash();
}

void StudioDocument::setLibrary(std::optional<GaitLibrary> library)
{
    m_library = std::move(library);
    // Libraries hold many gaits: no comparison, every set is a change.
    Q_EMIT libraryChanged();
}

void StudioDocument::setShapeRun(std::optional<ShapeRun> run)
{
    m_shapeRun = std::move(run);
    Q_EMIT shapeRunChanged();
}

void StudioDocument::markModified()
{
    // No clean state can be reached again until the next save.
    m_undo.resetClean();
}

void StudioDocument::setFileName(const QString &fileName)
{
    if (fileName == m_fileName)
        return;
    m_fileName = fileName;
    Q_EMIT fileNameChanged(fileName);
}

} // namespace loco
