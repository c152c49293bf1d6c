// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurematrix.h"
#include "hardware/messages.h"
#include "sim/failurescenario.h"

#include <QString>
#include <QWidget>

#include <functional>
#include <map>
#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace loco {

class FailureMatrixJob;
class FailureMapPlot;
class GaitLibraryDialog;
class RobotDiagnosisView;
class StudioDocument;

// Marks modules of the document's organism as healthy, stuck, limp or weak
// (document->setFailures, so every view replays at once), scores gaits under
// every combination of at most K stuck modules in the background and plots
// the result, and asks for training under the current failures. Shows the
// connected robot's own diagnosis with the action that adopts it, builds
// the document's gait library, and, until a matrix is evaluated, maps the
// library's gaits beside the healthy and robust gait per scenario.
class FailurePanel final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(FailurePanel)

public:
    explicit FailurePanel(StudioDocument *document, QWidget *parent = nullptr);
    ~FailurePanel() override;

    // Settings of the failure matrix.
    int maxFailed() const;
    void setMaxFailed(int k);                 // 1..3
    double evaluationSeconds() const;         // 0: each gait's own duration
    void setEvaluationSeconds(double seconds);
    bool includesAllFittingGaits() const;
    void setIncludeAllFittingGaits(bool all);
    void setEvaluationThreads(int threads);   // 0: all cores

    bool isEvaluating() const;
    // The last complete failure matrix (empty before the first).
    const FailureMatrix &matrix() const { return m_matrix; }
    FailureMapPlot *matrixPlot() const { return m_plot; }
    // Writes the map as PNG, SVG or PDF, or the matrix as CSV, by the
    // suffix; the message of what went wrong, or empty.
    QString exportMatrixTo(const QString &path) const;
    // Makes gait column `gait` current and plays it under row `scenario`.
    void playScenario(int gait, int scenario);
    // Editors of one module's row (1-based id), nullptr if there is none.
    QComboBox *stateEditor(int moduleId) const;
    QDoubleSpinBox *valueEditor(int moduleId) const;
    RobotDiagnosisView *diagnosisView() const { return m_diagnosis; }
    QPushButton *buildLibraryButton() const { return m_buildLibrary; }
    // The library dialog, made on first use.
    GaitLibraryDialog *libraryDialog();
    // True while the map shows the document's gait library (libraryMatrix).
    bool showsLibrary() const { return m_showsLibrary; }

public Q_SLOTS:
    // healthy → stuck at 0 → limp → weak at 0.5 → healthy.
    void cycleFailure(int moduleId);
    void setModuleFailure(int moduleId, loco::ModuleFailure failure);
    void resetAll();
    // Scores the selected gaits (the current one, or all fitting gaits, or
    // the travelling wave when none fits); false if it cannot start.
    bool evaluateCombinations();
    void cancelEvaluation();
    // Drops the matrix (and a running evaluation): another project is open.
    void clearMatrix();
    // Emits trainForScenariosRequested with the healthy robot and the
    // current scenario.
    void requestTraining();
    // What a connected robot says is wrong with its modules (module id →
    // short text), shown in the "Robot reports" column; empty clears it.
    void setRobotFaults(const std::map<int, QString> &faults);
    // The connected robot's own diagnosis (RobotClient::diagnosisReceived,
    // through the Hardware dock); cleared when the link ends.
    void setRobotDiagnosis(const loco::Diagnosis &diagnosis);
    void clearRobotDiagnosis();
    void showLibraryDialog();

Q_SIGNALS:
    void trainForScenariosRequested(const std::vector<loco::FailureScenario> &scenarios);
    void evaluationProgress(int done, int total);
    void evaluationFinished();   // matrix() holds the new result
    void evaluationStopped();    // cancelled or failed; matrix() unchanged

protected:
    void changeEvent(QEvent *event) override;

private:
    void rebuildRows();
    void refreshRows();
    void stateEdited(int moduleId, int comboIndex);
    void valueEdited(int moduleId, double value);
    void updateButtons();
    void jobEnded();
    void abandonJob();
    void exportMatrix();
    void retranslate();
    // Shows what `describe` says, and says it again after a language switch.
    void showStatus(std::function<QString()> describe);
    static QString stateName(ModuleHealth health);
    void showRobotFaults();
    void showLibraryMap(); // when no evaluated matrix is shown

    StudioDocument *m_document;
    QTableWidget *m_table = nullptr;
    QPushButton *m_reset = nullptr;
    QLabel *m_kLabel = nullptr;
    QSpinBox *m_k = nullptr;
    QLabel *m_secondsLabel = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QCheckBox *m_allGaits = nullptr;
    QPushButton *m_evaluate = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    std::function<QString()> m_describeStatus;
    FailureMapPlot *m_plot = nullptr;
    QPushButton *m_export = nullptr;
    QPushButton *m_train = nullptr;
    int m_threads = 0;
    FailureMatrix m_matrix;
    std::vector<int> m_matrixGaits; // document gait index per column, -1: travelling wave
    std::unique_ptr<FailureMatrixJob> m_job;
    std::map<int, QString> m_robotFaults;
    RobotDiagnosisView *m_diagnosis = nullptr;
    QPushButton *m_buildLibrary = nullptr;
    GaitLibraryDialog *m_libraryDialog = nullptr; // ours, made on first use
    bool m_showsLibrary = false;
};

} // namespace loco
