// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "document/optimizersettings.h"
#include "optim/optimizationrequest.h"
#include "optim/threadpriority.h"
#include "repeatseries.h"
#include "sim/failurescenario.h"
#include "stoppedrun.h"

#include <QPointer>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

class QJsonObject;

namespace loco {

class OptimizationForm;
class OptimizationJob;
class RunControls;
class SettingsBinding;
class ProgressPlot;
class StudioDocument;
struct ProgressRecord;

// The optimizer's form (all settings, thesis defaults), Start / Pause /
// Resume / Stop and a progress bar, bound to the studio document. The
// settings are the document's (SettingsBinding: every edit of the form is
// an undo step, and the form shows whatever the document holds). It owns the
// running job; a ProgressPlot given with setProgressPlot() gets one series
// per run. A finished run's best gait and its record are added to the
// document as one undo step. With repeats, the runs follow one another with
// seeds S, S+1, …, the plot draws their spread, and the best of them is
// added. A stopped run (or series) is kept in memory: Continue goes on
// with it exactly where an uninterrupted run would have gone, and when it
// ends its result takes the place of the gait and record its stop added,
// so stopping and continuing leaves one gait per run. When the document is
// replaced, a running optimization stops (its result belongs to the old
// robot and is dropped), the stopped run is forgotten, and the status and
// progress start empty.
class OptimizerPanel final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(OptimizerPanel)

public:
    explicit OptimizerPanel(QWidget *parent = nullptr);
    ~OptimizerPanel() override; // stops the run and waits for the iteration in flight

    void setDocument(StudioDocument *document);
    StudioDocument *document() const { return m_document; }
    void setProgressPlot(ProgressPlot *plot);
    ProgressPlot *progressPlot() const { return m_plot; }

    // The document's request (the form's without a document).
    OptimizationRequest settings() const;
    // These as the document's request (as the form shows them), one undo step.
    void setSettings(const OptimizationRequest &settings);
    // "Train for these failures": the failure panel's scenarios replace the
    // mode text until cleared. Undo steps, like every settings change.
    void setTrainingScenarios(const std::vector<FailureScenario> &scenarios);
    void clearTrainingScenarios();
    void setCheckpointPath(const QString &path);
    QString checkpointPath() const;
    OptimizationForm *form() const { return m_form; }

    // The current or last run's job (nullptr before the first run).
    OptimizationJob *job() const { return m_job.get(); }
    bool isRunning() const;

public Q_SLOTS:
    bool start();
    // Continues the run saved in a checkpoint (of the document's robot); its
    // method, CPG, task, training and seed replace the form's.
    bool startFromCheckpoint(const QString &path);
    // Continues the last stopped run of this document (canContinue()): what
    // it optimizes is its own, budget and threads are the form's.
    bool continueStopped();
    bool canContinue() const { return !whyNotContinue().has_value(); }
    void pause();
    void resume();
    void stop();
    QString statusText() const; // what the status line says now
    // How the next runs' evaluating threads are scheduled (default Background).
    void setThreadPriority(ThreadPriority priority) { m_priority = priority; }

Q_SIGNALS:
    // Before the job's thread starts: connections made here see every record.
    void jobStarted(loco::OptimizationJob *job);
    void bestGaitChanged(const loco::Gait &gait);        // on every improvement
    void runFinished(bool completed, int gaitIndex);      // gaitIndex: in the document, -1 when none was added
    void errorOccurred(const QString &message);

protected:
    void changeEvent(QEvent *event) override;

private:
    void buildControls();
    std::optional<QString> whyNotContinue() const; // nullopt: Continue can go on
    // The document was replaced: see the class comment.
    void resetForNewDocument();
    void addRunToDocument(std::optional<Gait> best, const QString &name, int &gaitIndex);
    void retranslate();
    // `restorePath` or `restoreState` (not both): the run to continue.
    bool startJob(const OptimizationRequest &settings, const QString &restorePath, const QJsonObject &restoreState);
    void keepStopped(std::optional<RepeatSeries> series);
    bool jobActive() const; // the current job is running, pausing, paused or stopping
    void onProgress(const ProgressRecord &record);
    void onFinished(bool completed);
    void startNextRepeat();
    void finishSeries(bool completed);
    QString seriesCheckpointPath(std::uint64_t seed) const;
    void updateControls();
    QString nextRunName(const OptimizationRequest &settings) const;
    void showStatus(const QString &text, bool error = false);
    void browseResume();

    QPointer<StudioDocument> m_document;
    QPointer<ProgressPlot> m_plot;
    std::unique_ptr<OptimizationJob> m_job;
    int m_plotRun = -1;
    QString m_runName;
    // The repeats being run (none for a single run), their name and spread in the plot.
    std::optional<RepeatSeries> m_series;
    QString m_seriesName;
    int m_plotSpread = -1;
    bool m_runFailed = false;
    ThreadPriority m_priority = ThreadPriority::Background;
    bool m_dropResult = false; // the run was of a document that is gone
    std::optional<StoppedRun> m_stopped; // the last stopped run, for Continue
    // The run (or series) going on continues a stopped one: its result
    // replaces what the stop added (UpdateRunCommand) instead of adding more.
    bool m_continuing = false;
    QString m_continuedName;    // a continued single run keeps its name…
    int m_continuedPlotRun = -1; // …and its series in the plot
    std::string m_runOrganismHash; // the robot the current job optimizes

    OptimizationForm *m_form = nullptr;
    SettingsBinding *m_settings = nullptr; // the form ↔ the document's settings
    RunControls *m_controls = nullptr;
};

} // namespace loco
