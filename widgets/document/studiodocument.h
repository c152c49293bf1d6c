// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gaitlibrary.h"
#include "gaitresults.h"
#include "namedgait.h"
#include "optimizersettings.h"
#include "optim/progressrecord.h"
#include "organism/organism.h"
#include "organism/orientation.h"
#include "playedscene.h"
#include "runobjective.h"
#include "shaperun.h"
#include "sim/failurescenario.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <map>
#include <optional>
#include <vector>

namespace loco {

// A grid being edited: any cells, valid or not (a draft may be saved).
struct GridCell
{
    int row = 0;
    int col = 0;
    bool operator<(const GridCell &o) const { return row != o.row ? row < o.row : col < o.col; }
    bool operator==(const GridCell &) const = default;
};
using GridCells = std::map<GridCell, Orientation>;

// One optimization run of the project, for its progress plot: what its
// fitness measures decides the axis it is drawn on.
struct RunRecord
{
    QString name;
    QString settings;
    std::vector<ProgressRecord> history;
    RunObjective objective = {};
};

// The studio's document: the organism being designed (as editable cells plus
// its validated Organism), the failure scenario the views play, the
// project's gaits and which one is selected, the optimizer and physics
// settings, the runs and the gait library. Whatever a project saves lives here and nowhere
// else. Every user edit goes through the undo stack, which owns the dirty
// flag (cleanChanged). Widgets observe the signals; they never keep their
// own copy of document state.
class StudioDocument final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StudioDocument)

public:
    // A whole document, for replace(): what a project file, a robot file or
    // New holds.
    struct Content
    {
        GridCells cells;
        QString name;
        QString description;
        QString fileName;
        FailureScenario failures;
        std::vector<NamedGait> gaits;
        int currentGait = -1;
        OptimizerSettings settings;
        std::vector<RunRecord> runs;
        std::map<QByteArray, GaitResults> results; // by gaitKey
        std::optional<GaitLibrary> library;
        std::optional<ShapeRun> shapeRun;
    };

    explicit StudioDocument(QObject *parent = nullptr);

    QUndoStack *undoStack() { return &m_undo; }
    const QUndoStack *undoStack() const { return &m_undo; }

    // Puts another document in place of this one (a project opened or
    // recovered, a robot file opened, New): every part is replaced, the undo
    // stack is emptied and clean, the change signals follow, and last
    // documentReplaced() tells every view to drop what it showed of the
    // old document (plots, maps, status lines).
    void replace(Content content);

    // --- organism -------------------------------------------------------
    const GridCells &cells() const { return m_cells; }
    QString name() const { return m_name; }
    QString description() const { return m_description; }
    // The validated organism, or nullopt while the cells are not a valid
    // robot (then validationErrors() says why; it can still be saved).
    const std::optional<Organism> &organism() const { return m_organism; }
    const Errors &validationErrors() const { return m_errors; }
    // Replaces cells, name and description without an undo command (for
    // loading and for the undo commands themselves).
    void setGrid(const GridCells &cells, const QString &name, const QString &description);
    // Convenience for loading a valid organism.
    void setOrganism(const Organism &organism);

    // One edit of the cells as SetCellsCommand makes it or undoes it: the
    // new cells, where the cells that stay went (the cell c before is
    // c + shift after: an edit at the top or left edge moves them all, as
    // the organism always starts at row 0, column 0), and what names
    // modules by number, moved along with its modules (modulenumbering.h).
    struct CellEdit
    {
        GridCells cells;
        GridCell shift;
        FailureScenario failures;
        std::optional<std::vector<FailureScenario>> trainingScenarios; // request.scenarios
    };
    // Applies it in one go: cellsEdited(), then organismChanged(), then
    // failuresChanged() and settingsChanged() when those changed, so no view
    // sees the new cells with the old numbers' failures.
    void applyCellEdit(const CellEdit &edit);
    static GridCells cellsOf(const Organism &organism);

    // --- failures -------------------------------------------------------
    const FailureScenario &failures() const { return m_failures; }
    void setFailures(const FailureScenario &failures);

    // --- gaits ----------------------------------------------------------
    const std::vector<NamedGait> &gaits() const { return m_gaits; }
    int addGait(const NamedGait &gait);          // returns its index
    void insertGait(int index, const NamedGait &gait); // before `index` (the size: at the end)
    void removeGait(int index);                   // the current gait moves with the list
    void renameGait(int index, const QString &name);
    void replaceGaits(std::vector<NamedGait> gaits);
    int currentGait() const { return m_currentGait; } // -1: none
    void setCurrentGait(int index);
    // True when gait `index` fits the current (valid) organism (gaitFitsOrganism).
    bool gaitFits(int index) const;

    // --- what is played ---------------------------------------------------
    // The built-in travelling wave for the valid robot, with the document's
    // physics and fitness weights; nullopt without a valid robot.
    std::optional<NamedGait> builtInWave() const;
    // What plays: see PlayedScene. Nullopt without a valid robot.
    std::optional<PlayedScene> playedScene() const;

    // --- optimizer and physics settings ---------------------------------
    const OptimizerSettings &settings() const { return m_settings; }
    // The physics the built-in wave plays with and the next run simulates.
    const SimConfig &physics() const { return m_settings.request.sim; }
    // Without an undo command (for loading and for SetSettingsCommand).
    void setSettings(const OptimizerSettings &settings);

    // --- what is known of each gait -------------------------------------
    // By gaitKey, so equal gaits share them and they follow a gait through
    // renames, deletions and undo. Nothing for a gait never measured.
    const GaitResults *results(const QByteArray &key) const;
    const std::map<QByteArray, GaitResults> &allResults() const { return m_results; }
    // The simulated parts are a cache (GaitResults): set without an undo
    // step and without marking the project modified, stamped with this
    // build's resultsTool().
    void setHealthyRun(const QByteArray &key, const HealthyRun &run);
    void setScenarioFitness(const QByteArray &key, const ScenarioFitness &fitness);
    void setRangeSpread(const QByteArray &key, const RangeSpreadResult &spread);
    // The robot's measured result (for SetRobotResultCommand); nullopt clears it.
    void setRobotResult(const QByteArray &key, const std::optional<RobotResult> &result);

    // --- gait library -----------------------------------------------------
    // One gait per failure scenario of the organism (gaitlibrary.h), built
    // in the Failures dock; a cancelled build leaves the entries it
    // finished, so the next build resumes from them. Nullopt: none.
    const std::optional<GaitLibrary> &library() const { return m_library; }
    // True when there is a library and it was built for the current
    // (valid) organism: a library of another robot is kept, not used.
    bool libraryFits() const;
    // Without an undo command (for loading and for SetLibraryCommand).
    void setLibrary(std::optional<GaitLibrary> library);

    // --- shape search -----------------------------------------------------
    // The last Suggest shapes… run (shaperun.h): its settings and scored
    // shapes, also a cancelled run's, which the next run with the same
    // settings continues. Nullopt: none.
    const std::optional<ShapeRun> &shapeRun() const { return m_shapeRun; }
    // Without an undo command (for loading and for SetShapeRunCommand).
    void setShapeRun(std::optional<ShapeRun> run);

    // --- run histories ----------------------------------------------------
    const std::vector<RunRecord> &runs() const { return m_runs; }
    void addRun(const RunRecord &run);
    void removeRun(int index);
    void replaceRuns(std::vector<RunRecord> runs);

    // Marks unsaved work that no command made (a recovered copy): no clean
    // state can be reached again until the next save.
    void markModified();

    // --- file -----------------------------------------------------------
    QString fileName() const { return m_fileName; }
    void setFileName(const QString &fileName);

Q_SIGNALS:
    // An edit of the cells (or its undo or redo), just before its
    // organismChanged(); a load or replace() never says it. Views that
    // draw the grid keep their drawing still and move it by `shift`.
    void cellsEdited(loco::GridCell shift);
    void organismChanged();       // cells, validity, name or description
    void failuresChanged();
    void gaitsChanged();
    void currentGaitChanged(int index);
    void settingsChanged();
    void fileNameChanged(const QString &fileName);
    void runsChanged();
    void resultsChanged(const QByteArray &key);
    void libraryChanged();
    void shapeRunChanged();
    // After replace(): the document is another one; views drop whatever
    // they keep of the old one.
    void documentReplaced();

private:
    void revalidate();
    GaitResults &simulatedResults(const QByteArray &key);

    QUndoStack m_undo;
    GridCells m_cells;
    QString m_name;
    QString m_description;
    std::optional<Organism> m_organism;
    Errors m_errors;
    FailureScenario m_failures;
    std::vector<NamedGait> m_gaits;
    int m_currentGait = -1;
    OptimizerSettings m_settings;
    std::vector<RunRecord> m_runs;
    std::map<QByteArray, GaitResults> m_results;
    std::optional<GaitLibrary> m_library;
    std::optional<ShapeRun> m_shapeRun;
    QString m_fileName;
};

} // namespace loco
