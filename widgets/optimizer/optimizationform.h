// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/optimizersettings.h"
#include "optim/optimizationrequest.h"
#include "sim/failurescenario.h"

#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QSpinBox;
class QToolButton;

namespace loco {

class MethodForm;
class PhysicsForm;

// The optimizer's settings as a form with the thesis's defaults: CPG,
// method and its coefficients, task, budget, evaluation time, seed and
// repeats, threads, r_min (Table 4.1 for
// the robot and CPG until the user changes it), P'_E, failure training and
// aggregate, the physics and fitness weights, and the checkpoint file. It
// holds no state of its own that a project keeps: it shows values
// (setValues) and says which field the user edited (edited), and the
// Optimizer dock turns that into the document's settings.
class OptimizationForm final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(OptimizationForm)

public:
    explicit OptimizationForm(QWidget *parent = nullptr);

    OptimizationRequest settings() const;
    void setSettings(const OptimizationRequest &settings);
    // Everything the form shows: the request, the repeats, the checkpoint.
    OptimizerSettings values() const;
    // Shows `values` without emitting edited().
    void setValues(const OptimizerSettings &values);
    // The failure panel's scenarios replace the mode text until cleared.
    void setTrainingScenarios(const std::vector<FailureScenario> &scenarios);
    void clearTrainingScenarios();
    void setCheckpointPath(const QString &path);
    QString checkpointPath() const;
    // Runs of these settings with seeds S, S+1, …: 1 for a single run.
    int repeats() const;
    void setRepeats(int repeats);
    // The robot's name (for Table 4.1) and the line shown for it.
    void setRobot(const QString &name, const QString &description);

Q_SIGNALS:
    // The user changed a field; `field` is its key in the request's JSON
    // ("seed", "sim.friction", "c1", ...; "budget" for its value and kind,
    // "scenarios" for "Use mode"). Never emitted while values are set.
    void edited(const QString &field);

protected:
    void changeEvent(QEvent *event) override;

private:
    void addSearchRows(QFormLayout *form);
    void addRunRows(QFormLayout *form);
    void addTrainingRows(QFormLayout *form);
    void addCheckpointRow(QFormLayout *form);
    void connectFields();
    void notify(const QString &field);
    void retranslate();
    void updateMethodDependentFields();
    void showBudget(int kind, int value);
    void refreshDefaultRMin();
    double defaultRMin() const;
    void browseCheckpoint();

    struct Labels
    {
        QLabel *robot, *cpg, *method, *starts, *task, *budget, *seconds, *seed, *repeats, *threads, *rMin, *floor, *failures,
            *aggregate, *checkpoint;
    };
    Labels m_labels{};
    QString m_robotName;
    std::optional<std::vector<FailureScenario>> m_scenarios;
    std::string m_scenarioSource; // where m_scenarios came from (a checkpoint may name a file)
    bool m_updatingForm = false;
    bool m_applying = false;        // setValues / setSettings at work: no edited()
    bool m_rMinEdited = false;      // then the user's r_min, not Table 4.1's
    bool m_floorEdited = false;
    // The budget spin box keeps one value per kind: iterations, true
    // evaluations, minutes; m_budgetShown is the kind it shows now.
    int m_budgetValues[3] = {30, 3000, 10};
    int m_budgetShown = 0;

    QLabel *m_robotLabel = nullptr;
    QComboBox *m_cpg = nullptr;
    QComboBox *m_method = nullptr;
    QComboBox *m_starts = nullptr;
    QCheckBox *m_mirror = nullptr;
    QComboBox *m_task = nullptr;
    QComboBox *m_budgetKind = nullptr;
    QSpinBox *m_budget = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QSpinBox *m_seed = nullptr;
    QSpinBox *m_repeats = nullptr;
    QSpinBox *m_threads = nullptr;
    QDoubleSpinBox *m_rMin = nullptr;
    QDoubleSpinBox *m_floor = nullptr;
    QComboBox *m_failures = nullptr;
    QLabel *m_scenarioLabel = nullptr;
    QToolButton *m_clearScenarios = nullptr;
    QComboBox *m_aggregate = nullptr;
    QLineEdit *m_checkpoint = nullptr;
    QToolButton *m_browseCheckpoint = nullptr;
    MethodForm *m_methodForm = nullptr;
    PhysicsForm *m_physics = nullptr;
};

} // namespace loco
