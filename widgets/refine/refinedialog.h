// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"

#include <QDialog>
#include <QString>

#include <memory>
#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace loco {

class PoseSource;
class Refinement;
class RefinementRecord;
class RefinePlot;
class RobotClient;
class RobotRefinement;
class StudioDocument;
class TrialRunner;

// Hardware ▸ Refine on robot…: the document's current gait refined in a few
// trials on the robot (docs/refinement.md), each trial's fitness plotted as
// it comes. Stop cancels the trial under way; Resume goes on with the same
// candidates. "Add to project" adds the best gait so far, with its trials
// recorded, as one undoable step. Every trial is also appended to a record
// file, which `loco refine --resume` can continue.
class RefineDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RefineDialog)

public:
    // `gaitIndex` is one of the document's gaits; `robotUrl` prefills the
    // robot's address (the Hardware panel's).
    RefineDialog(StudioDocument *document, int gaitIndex, const QString &robotUrl, QWidget *parent = nullptr);
    ~RefineDialog() override; // stops the robot when a trial is under way

    // For tests and the studio's own wiring.
    QLineEdit *robotEdit() const { return m_robot; }
    QLineEdit *trackerEdit() const { return m_tracker; }
    QCheckBox *resetBox() const { return m_reset; }
    QSpinBox *trialsBox() const { return m_trials; }
    QDoubleSpinBox *secondsBox() const { return m_seconds; }
    QComboBox *methodBox() const { return m_method; }
    QPushButton *startButton() const { return m_start; }
    QPushButton *stopButton() const { return m_stop; }
    QPushButton *resumeButton() const { return m_resume; }
    QPushButton *addButton() const { return m_add; }
    RefinePlot *plot() const { return m_plot; }
    QPushButton *resumeRecordButton() const { return m_resumeRecord; }
    QString recordPath() const { return m_recordPath; }
    // Goes on with the run a record holds (one this dialog or `loco refine`
    // wrote for this gait): its settings fill the form, its trials are
    // replayed, not rerun, and the rest run on the robot. The trial count
    // may be raised beyond the record's before. False (the reason in the
    // status line) when the record cannot be read or is of another gait.
    bool resumeFromRecord(const QString &path);
    int trialsDone() const;
    bool isRunning() const;

Q_SIGNALS:
    // The run ended: its budget spent, stopped, or failed.
    void runEnded();

protected:
    void changeEvent(QEvent *event) override;

private:
    void startRun();
    void onConnected();
    void startTrials();
    void stopRun();
    void resumeRun();
    void addToProject();
    void onTrialRecorded(int index, double fitness, double dx);
    void onEnded(bool stopped, const QString &error);
    void updateButtons();
    void setStatus(const QString &text);
    void retranslate();

    StudioDocument *m_document;
    QString m_gaitName;
    Gait m_gait;
    QLineEdit *m_robot = nullptr;
    QLineEdit *m_tracker = nullptr;
    QCheckBox *m_reset = nullptr;
    QSpinBox *m_trials = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QComboBox *m_method = nullptr;
    QComboBox *m_parameters = nullptr;
    QSpinBox *m_seed = nullptr;
    RefinePlot *m_plot = nullptr;
    QLabel *m_status = nullptr;
    QLabel *m_putBackLabel = nullptr;
    QPushButton *m_putBack = nullptr;
    QPushButton *m_start = nullptr;
    QPushButton *m_stop = nullptr;
    QPushButton *m_resume = nullptr;
    QPushButton *m_add = nullptr;
    QPushButton *m_resumeRecord = nullptr;
    QLabel *m_labels[7] = {};
    QLabel *m_seedLabel = nullptr;

    std::unique_ptr<RobotClient> m_client;
    std::unique_ptr<PoseSource> m_poses;
    std::unique_ptr<TrialRunner> m_runner;
    std::unique_ptr<Refinement> m_refinement;
    std::unique_ptr<RefinementRecord> m_record;
    std::unique_ptr<RobotRefinement> m_run;
    QString m_recordPath;
    std::unique_ptr<RefinementRecord> m_resumeFrom; // a record to go on with, until connected
    QString m_robotName;
    double m_runSeconds = 0;
    bool m_connecting = false;
    bool m_added = false;
};

} // namespace loco
