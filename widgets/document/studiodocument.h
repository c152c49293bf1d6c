#pragma once

#include "gait/gait.h"
#include "optim/progressrecord.h"
#include "organism/organism.h"
#include "organism/orientation.h"
#include "sim/failurescenario.h"

#include <QJsonObject>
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

// A gait of the project with the name it is listed under.
struct NamedGait
{
    QString name;
    Gait gait;
};

// One optimization run of the project, for its progress plot.
struct RunRecord
{
    QString name;
    QString settings;
    std::vector<ProgressRecord> history;
};

// The studio's document: the organism being designed (as editable cells plus
// its validated Organism), the failure scenario the views play, the
// project's gaits and which one is selected. Every user edit goes through
// the undo stack, which owns the dirty flag (cleanChanged). Widgets observe
// the signals; they never keep their own copy of the robot.
class StudioDocument final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StudioDocument)

public:
    explicit StudioDocument(QObject *parent = nullptr);

    QUndoStack *undoStack() { return &m_undo; }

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
    // True when the gait was made for the current (valid) organism.
    bool gaitFits(int index) const;

    // --- optimizer settings and run histories ---------------------------
    QJsonObject optimizerSettings() const { return m_optimizerSettings; }
    void setOptimizerSettings(const QJsonObject &settings);
    const std::vector<RunRecord> &runs() const { return m_runs; }
    void addRun(const RunRecord &run);
    void replaceRuns(std::vector<RunRecord> runs);

    // Marks a change that is not an undoable edit (new gait, run, failure
    // edit) as unsaved: the undo stack still owns the flag.
    void markModified();

    // --- file -----------------------------------------------------------
    QString fileName() const { return m_fileName; }
    void setFileName(const QString &fileName);

Q_SIGNALS:
    void organismChanged();       // cells, validity, name or description
    void failuresChanged();
    void gaitsChanged();
    void currentGaitChanged(int index);
    void fileNameChanged(const QString &fileName);
    void runsChanged();

private:
    void revalidate();

    QUndoStack m_undo;
    GridCells m_cells;
    QString m_name;
    QString m_description;
    std::optional<Organism> m_organism;
    Errors m_errors;
    FailureScenario m_failures;
    std::vector<NamedGait> m_gaits;
    int m_currentGait = -1;
    QJsonObject m_optimizerSettings;
    std::vector<RunRecord> m_runs;
    QString m_fileName;
};

} // namespace loco
