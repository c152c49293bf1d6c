// SPDX-License-Identifier: GPL-3.0-or-later
#include "optimizerpanel.h"

#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "document/updateruncommand.h"
#include "optimizationform.h"
#include "optimizationjob.h"
#include "progressplot.h"
#include "runcontrols.h"
#include "runstatustext.h"
#include "settingsbinding.h"
#include "statusline.h"
#include "verticalscrollarea.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonObject>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace loco {

OptimizerPanel::OptimizerPanel(QWidget *parent) : QWidget(parent)
{
    buildControls();
    retranslate();
}

OptimizerPanel::~OptimizerPanel()
{
    m_job.reset(); // stops and joins before the widgets it reports to go away
}

void OptimizerPanel::buildControls()
{
    m_form = new OptimizationForm(this);
    m_settings = new SettingsBinding(m_form);
    m_controls = new RunControls(this);

    // The form scrolls on a short screen; the run controls stay in view under it.
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new VerticalScrollArea(m_form, this), 1);
    layout->addWidget(m_controls);

    connect(m_controls->startButton(), &QPushButton::clicked, this, &OptimizerPanel::start);
    connect(m_controls->pauseButton(), &QPushButton::clicked, this, &OptimizerPanel::pause);
    connect(m_controls->resumeButton(), &QPushButton::clicked, this, &OptimizerPanel::resume);
    connect(m_controls->stopButton(), &QPushButton::clicked, this, &OptimizerPanel::stop);
    connect(m_controls->continueButton(), &QPushButton::clicked, this, &OptimizerPanel::continueStopped);
    connect(m_controls->continueFromFileButton(), &QPushButton::clicked, this, &OptimizerPanel::browseResume);
}

void OptimizerPanel::retranslate()
{
    updateControls(); // the tooltips that say why a button is off
}

void OptimizerPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

void OptimizerPanel::setDocument(StudioDocument *document)
{
    if (m_document == document)
        return;
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document) {
        connect(m_document, &StudioDocument::organismChanged, this, &OptimizerPanel::updateControls);
        connect(m_document, &StudioDocument::documentReplaced, this, &OptimizerPanel::resetForNewDocument);
        connect(m_document, &QObject::destroyed, this, &OptimizerPanel::updateControls);
    }
    m_settings->setDocument(m_document);
    updateControls();
}

void OptimizerPanel::setProgressPlot(ProgressPlot *plot)
{
    m_plot = plot;
    m_plotRun = -1;
}

OptimizationRequest OptimizerPanel::settings() const
{
    return m_settings->values().request;
}

void OptimizerPanel::setSettings(const OptimizationRequest &settings)
{
    m_settings->setRequest(settings, [] { return tr("Change the optimizer settings"); });
}

void OptimizerPanel::setTrainingScenarios(const std::vector<FailureScenario> &scenarios)
{
    m_settings->setTrainingScenarios(scenarios, [] { return tr("Train for the failure scenarios"); });
}

void OptimizerPanel::clearTrainingScenarios()
{
    m_settings->clearTrainingScenarios();
}

QString OptimizerPanel::statusText() const
{
    return m_controls->status()->message();
}

void OptimizerPanel::resetForNewDocument()
{
    m_series.reset(); // no further repeats, and no result for the new project
    m_stopped.reset(); // nor a run of the old one to continue
    m_continuing = false;
    if (jobActive()) {
        m_dropResult = true;
        stop();
    }
    m_controls->status()->clearMessage();
    QProgressBar *progress = m_controls->progressBar();
    progress->setRange(0, 1);
    progress->setValue(0);
    progress->resetFormat();
    updateControls();
}

void OptimizerPanel::setCheckpointPath(const QString &path)
{
    m_settings->setCheckpointPath(path);
}

QString OptimizerPanel::checkpointPath() const
{
    return m_settings->values().checkpointPath;
}

bool OptimizerPanel::isRunning() const
{
    return m_series || jobActive(); // between two repeats the series runs on
}

bool OptimizerPanel::jobActive() const
{
    if (!m_job)
        return false;
    const auto s = m_job->state();
    return s != OptimizationJob::State::Ready && s != OptimizationJob::State::Finished;
}

void OptimizerPanel::updateControls()
{
    const bool organismOk = m_document && m_document->organism();
    // The robot's name picks Table 4.1's r_min.
    if (!m_document)
        m_form->setRobot(QString(), tr("No project"));
    else if (organismOk)
        m_form->setRobot(m_document->name(),
                         tr("%1 — %n module(s)", nullptr, m_document->organism()->moduleCount())
                             .arg(m_document->name().isEmpty() ? tr("untitled") : m_document->name()));
    else
        m_form->setRobot(m_document->name(), tr("not a valid robot"));

    QString why;
    if (!m_document)
        why = tr("there is no project");
    else if (!organismOk)
        why = m_document->validationErrors().empty()
                  ? tr("the robot is not valid")
                  : tr("the robot is not valid: %1").arg(QString::fromStdString(m_document->validationErrors().front().message));
    const auto state = m_job ? m_job->state() : OptimizationJob::State::Ready;
    const bool active = isRunning();
    m_form->setEnabled(!active);
    QPushButton *start = m_controls->startButton();
    start->setEnabled(!active && organismOk);
    start->setToolTip(!why.isEmpty() ? tr("Cannot start: %1").arg(why)
                      : active       ? tr("A run is in progress")
                                     : tr("Optimize the robot's gait with these settings"));
    const std::optional<QString> noContinue = whyNotContinue();
    QPushButton *continueRun = m_controls->continueButton();
    continueRun->setEnabled(!noContinue);
    continueRun->setToolTip(noContinue ? *noContinue
                            : m_stopped->series
                                ? tr("Continue the repeats of “%1” where they were stopped; the best run's gait "
                                     "takes the place of the one the stop added")
                                      .arg(m_stopped->name)
                                : tr("Continue “%1” from iteration %2 with the budget set above; its gait takes the "
                                     "place of the one the stop added")
                                      .arg(m_stopped->name)
                                      .arg(m_stopped->iterations));
    QPushButton *fromFile = m_controls->continueFromFileButton();
    fromFile->setEnabled(!active && organismOk);
    fromFile->setToolTip(!why.isEmpty() ? tr("Cannot continue: %1").arg(why)
                                        : tr("Continue a run saved in a checkpoint file, for this robot"));
    m_controls->pauseButton()->setEnabled(state == OptimizationJob::State::Running);
    m_controls->resumeButton()->setEnabled(state == OptimizationJob::State::Pausing
                                           || state == OptimizationJob::State::Paused);
    m_controls->stopButton()->setEnabled(state == OptimizationJob::State::Running
                                         || state == OptimizationJob::State::Pausing
                                         || state == OptimizationJob::State::Paused);
}

std::optional<QString> OptimizerPanel::whyNotContinue() const
{
    if (isRunning())
        return tr("A run is in progress");
    if (!m_stopped)
        return tr("Nothing to continue: a stopped run can be continued until another run starts or another "
                  "project is opened");
    if (!m_document || !m_document->organism() || m_document->organism()->contentHash() != m_stopped->organismHash)
        return tr("Cannot continue “%1”: the robot has changed since it was stopped").arg(m_stopped->name);
    return std::nullopt;
}

QString OptimizerPanel::nextRunName(const OptimizationRequest &settings) const
{
    // "pso sine #3": one more than the highest number the project uses.
    const QString prefix = settings.shortName() + QStringLiteral(" #");
    int highest = 0;
    if (m_document) {
        for (const NamedGait &g : m_document->gaits()) {
            if (!g.name.startsWith(prefix))
                continue;
            bool ok = false;
            const int n = g.name.mid(prefix.size()).toInt(&ok);
            if (ok)
                highest = std::max(highest, n);
        }
    }
    return prefix + QString::number(highest + 1);
}

void OptimizerPanel::showStatus(const QString &text, bool error)
{
    m_controls->status()->setMessage(text, error);
    if (error)
        Q_EMIT errorOccurred(text);
}

bool OptimizerPanel::start()
{
    if (isRunning())
        return false;
    const OptimizationRequest s = settings();
    const int repeats = m_settings->values().repeats;
    m_series.reset();
    if (repeats > 1) {
        m_series.emplace(s, repeats);
        m_seriesName = nextRunName(s);
        m_plotSpread = -1; // made with the first repeat's job, once the settings proved valid
    }
    m_continuing = false;
    const bool started = startJob(s, QString(), QJsonObject());
    if (!started)
        m_series.reset();
    else
        m_stopped.reset(); // a new run: the stopped one is no longer the last
    return started;
}

bool OptimizerPanel::continueStopped()
{
    if (const auto why = whyNotContinue()) {
        showStatus(*why, true);
        return false;
    }
    const StoppedRun stopped = *m_stopped;
    std::optional<RepeatSeries> series;
    QString error;
    const auto request = stopped.continuation(settings(), series, &error);
    if (!request) {
        showStatus(error, true);
        return false;
    }
    // The form shows what runs again (one undo step, if it had changed since).
    const OptimizationRequest shown = series ? series->base() : *request;
    m_settings->setRequest(shown, [] { return tr("Continue the stopped run"); });

    m_series = series;
    if (series) {
        m_seriesName = stopped.name;
        m_plotSpread = m_plot && m_plot->hasSpread(stopped.plotSpread) ? stopped.plotSpread : -1;
    }
    m_continuing = true;
    m_continuedName = series ? QString() : stopped.name;
    m_continuedPlotRun = stopped.plotRun;
    const bool started = startJob(*request, QString(), stopped.state);
    m_continuedPlotRun = -1;
    if (!started) {
        m_series.reset();
        m_continuing = false;
        m_continuedName.clear();
        updateControls();
        return false;
    }
    m_stopped.reset();
    updateControls();
    return true;
}

// Each repeat keeps its own checkpoint: "run.ckpt" becomes "run-seed3.ckpt".
QString OptimizerPanel::seriesCheckpointPath(std::uint64_t seed) const
{
    const QString path = checkpointPath();
    if (path.isEmpty() || !m_series)
        return path;
    const QFileInfo info(path);
    const QString suffix = info.suffix().isEmpty() ? QString() : QStringLiteral(".") + info.suffix();
    return info.dir().filePath(QStringLiteral("%1-seed%2%3").arg(info.completeBaseName()).arg(seed).arg(suffix));
}

bool OptimizerPanel::startFromCheckpoint(const QString &path)
{
    if (isRunning())
        return false;
    const auto checkpoint = loadCheckpointFile(path.toStdString());
    if (!checkpoint) {
        showStatus(QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(path), QString::fromStdString(checkpoint.error().message)), true);
        return false;
    }
    // The checkpoint says what was optimized; budget and threads stay the form's.
    const auto s = OptimizationRequest::fromCheckpoint(*checkpoint, settings());
    if (!s) {
        showStatus(QStringLiteral("%1: %2").arg(QDir::toNativeSeparators(path), s.error().text()), true);
        return false;
    }
    m_settings->setRequest(*s, [] { return tr("Continue from checkpoint"); });
    m_series.reset();
    m_continuing = false;
    const bool started = startJob(*s, path, QJsonObject());
    if (started)
        m_stopped.reset();
    return started;
}

bool OptimizerPanel::startJob(const OptimizationRequest &settings, const QString &restorePath,
                              const QJsonObject &restoreState)
{
    if (jobActive())
        return false;
    if (!m_document || !m_document->organism()) {
        showStatus(tr("Cannot start: the robot is not valid."), true);
        return false;
    }
    auto job = std::make_unique<OptimizationJob>(*m_document->organism(), settings);
    if (!job->isValid()) {
        showStatus(job->errorString(), true);
        return false;
    }
    job->setCheckpointPath(seriesCheckpointPath(settings.seed));
    job->setThreadPriority(m_priority);
    QString error;
    if (!restorePath.isEmpty() && !job->restoreCheckpoint(restorePath, &error)) {
        showStatus(error, true);
        return false;
    }
    if (!restoreState.isEmpty() && !job->restoreState(restoreState, &error)) {
        showStatus(error, true);
        return false;
    }
    m_job = std::move(job); // the previous job has finished; its thread is joined here
    m_runOrganismHash = m_document->organism()->contentHash();
    OptimizationJob *j = m_job.get();
    connect(j, &OptimizationJob::progress, this, &OptimizerPanel::onProgress);
    connect(j, &OptimizationJob::bestImproved, this, &OptimizerPanel::bestGaitChanged);
    connect(j, &OptimizationJob::stateChanged, this, [this](OptimizationJob::State state) {
        if (state == OptimizationJob::State::Pausing)
            showStatus(tr("Pausing after this iteration…"));
        else if (state == OptimizationJob::State::Paused) {
            const int iteration = m_job->history().empty() ? 0 : m_job->history().back().iteration;
            showStatus(m_job->checkpointPath().isEmpty()
                           ? tr("Paused after iteration %1.").arg(iteration)
                           : tr("Paused after iteration %1; saved in %2.")
                                 .arg(iteration)
                                 .arg(QDir::toNativeSeparators(m_job->checkpointPath())));
        }
        else if (state == OptimizationJob::State::Stopping)
            showStatus(tr("Stopping after this iteration…"));
        updateControls();
    });
    connect(j, &OptimizationJob::failed, this, [this](const QString &message) {
        m_runFailed = true;
        showStatus(message, true);
    });
    connect(j, &OptimizationJob::finished, this, &OptimizerPanel::onFinished);

    m_runFailed = false;
    if (m_series && m_plot && m_plotSpread < 0) {
        const std::uint64_t first = m_series->base().seed;
        m_plotSpread = m_plot->addSpread(m_seriesName,
                                         tr("%1, seeds %2 – %3")
                                             .arg(settings.shortName())
                                             .arg(first)
                                             .arg(first + std::uint64_t(m_series->count()) - 1),
                                         j->objective());
    }
    const bool resumed = !restorePath.isEmpty() || !restoreState.isEmpty();
    m_runName = m_series                      ? tr("%1 seed %2").arg(m_seriesName).arg(settings.seed)
                : !m_continuedName.isEmpty() ? m_continuedName
                                              : nextRunName(settings);
    m_continuedName.clear();
    // A continued run goes on drawing where its stop left it.
    if (m_plot && !restoreState.isEmpty() && m_plot->hasRun(m_continuedPlotRun))
        m_plotRun = m_continuedPlotRun;
    else
        m_plotRun = m_plot ? m_plot->addHistory(m_runName, j->settingsText(), j->history(), j->objective(),
                                                m_series ? m_plotSpread : -1)
                           : -1;
    const RunBudget budget = settings.budget();
    QProgressBar *progress = m_controls->progressBar();
    progress->setRange(0, budget.iterations > 0 ? budget.iterations : static_cast<int>(budget.evaluations));
    progress->setValue(0);
    progress->setFormat(tr("Starting…"));
    if (m_series)
        showStatus(tr("Running %1: run %2 of %3 (seed %4)…")
                       .arg(m_seriesName)
                       .arg(m_series->finishedCount() + 1)
                       .arg(m_series->count())
                       .arg(settings.seed));
    else
        showStatus(!resumed ? tr("Running %1…").arg(m_runName)
                            : tr("Continuing %1 from iteration %2…").arg(m_runName).arg(j->history().size()));
    if (j->bestGait())
        Q_EMIT bestGaitChanged(*j->bestGait());
    Q_EMIT jobStarted(j);
    j->start();
    updateControls();
    return true;
}

void OptimizerPanel::pause()
{
    if (m_job)
        m_job->pause();
}

void OptimizerPanel::resume()
{
    if (m_job)
        m_job->resume();
}

void OptimizerPanel::stop()
{
    if (m_series && !jobActive()) {
        // Between two repeats: the next one does not start, and Continue starts it.
        m_stopped = StoppedRun{QJsonObject(), m_series->next(), m_seriesName, m_runOrganismHash, 0, -1, *m_series,
                               m_plotSpread};
        finishSeries(false);
    } else if (m_job) {
        m_job->stop();
    }
}

void OptimizerPanel::onProgress(const ProgressRecord &record)
{
    if (m_dropResult)
        return; // a run of the project that was closed, winding down
    const RunBudget budget = m_job->settings().budget();
    QProgressBar *progress = m_controls->progressBar();
    progress->setValue(budget.iterations > 0 ? std::min(record.iteration, budget.iterations)
                                             : static_cast<int>(std::min(record.trueEvaluations, budget.evaluations)));
    progress->setFormat(RunStatusText::progress(record, budget, m_series ? &*m_series : nullptr));
    if (m_job->state() == OptimizationJob::State::Running)
        showStatus(RunStatusText::running(record));
    if (m_plot && m_plotRun >= 0)
        m_plot->appendRecord(m_plotRun, record);
}

void OptimizerPanel::onFinished(bool completed)
{
    if (m_dropResult) {
        m_dropResult = false;
        m_series.reset();
        m_continuing = false;
        updateControls();
        Q_EMIT runFinished(false, -1);
        return;
    }
    if (m_series) {
        const RepeatSeries before = *m_series; // this repeat still to run, for Continue
        m_series->record(m_job->bestGait());
        if (completed && !m_runFailed && m_series->hasNext()) {
            // Not from inside the finished job's signal: starting replaces (destroys) that job.
            QMetaObject::invokeMethod(this, &OptimizerPanel::startNextRepeat, Qt::QueuedConnection);
            return;
        }
        if (!completed)
            keepStopped(before);
        finishSeries(completed && !m_runFailed && !m_series->hasNext());
        return;
    }
    if (!completed)
        keepStopped(std::nullopt);
    const bool updated = m_continuing;
    int index = -1;
    const auto &best = m_job->bestGait();
    addRunToDocument(best, m_runName, index);
    if (m_plot)
        m_plot->replotNow();
    const int iterations = m_job->history().empty() ? 0 : m_job->history().back().iteration;
    const long long evaluations = m_job->history().empty() ? 0 : m_job->history().back().trueEvaluations;
    if (best && best->fitness && !m_runFailed) { // keep a failure's message
        showStatus(RunStatusText::runEnded(completed, m_stopped.has_value(), updated, *best->fitness, iterations,
                                           evaluations, m_runName));
    } else if (!m_runFailed) {
        showStatus(tr("Stopped before the first iteration."));
    }
    QProgressBar *progress = m_controls->progressBar();
    if (completed)
        progress->setValue(progress->maximum());
    progress->setFormat(completed ? tr("Done") : tr("Stopped at iteration %1").arg(iterations));
    updateControls();
    Q_EMIT runFinished(completed, index);
}

// What Continue needs of the run that just stopped (with repeats: the
// series as it stood before this repeat, which is the one to go on with).
void OptimizerPanel::keepStopped(std::optional<RepeatSeries> series)
{
    m_stopped.reset();
    if (m_runFailed || !m_job)
        return;
    const QString name = series ? m_seriesName : m_runName;
    m_stopped = StoppedRun::of(*m_job, std::move(series), name, m_runOrganismHash, m_plotRun, m_plotSpread);
}

// The run's best gait (named `name`, made current) and the record of its
// last job, as one undo step. A continued run's replace what its stop added.
void OptimizerPanel::addRunToDocument(std::optional<Gait> best, const QString &name, int &gaitIndex)
{
    gaitIndex = -1;
    const bool update = m_continuing;
    m_continuing = false;
    if (!m_document)
        return;
    std::optional<NamedGait> gait;
    if (best)
        gait = NamedGait{name, std::move(*best)};
    std::optional<RunRecord> record;
    if (m_job && !m_job->history().empty())
        record = RunRecord{name, m_job->settingsText(), m_job->history(), m_job->objective()};
    if (!gait && !record)
        return;
    if (update) {
        auto *command = new UpdateRunCommand(m_document, std::move(gait), std::move(record),
                                             [name] { return tr("Update run “%1”").arg(name); });
        gaitIndex = command->gaitIndex();
        m_document->undoStack()->push(command);
        return;
    }
    auto *command = new AddRunCommand(m_document, std::move(gait), std::move(record),
                                      [name] { return tr("Add run “%1”").arg(name); });
    gaitIndex = command->gaitIndex();
    m_document->undoStack()->push(command);
}

void OptimizerPanel::startNextRepeat()
{
    if (m_series && !startJob(m_series->next(), QString(), QJsonObject()))
        finishSeries(false);
}

void OptimizerPanel::finishSeries(bool completed)
{
    const RepeatSeries series = *m_series;
    m_series.reset();
    const bool updated = m_continuing;
    int index = -1;
    const auto best = series.bestGait();
    addRunToDocument(best, m_seriesName, index);
    if (m_plot)
        m_plot->replotNow();
    if (!m_runFailed)
        showStatus(best ? RunStatusText::seriesEnded(completed, m_stopped.has_value(), updated, m_seriesName,
                                                     series.summary())
                        : tr("Stopped before the first iteration."));
    QProgressBar *progress = m_controls->progressBar();
    if (completed)
        progress->setValue(progress->maximum());
    progress->setFormat(completed ? tr("Done: %n run(s)", nullptr, series.finishedCount())
                                  : tr("Stopped after %n run(s)", nullptr, series.finishedCount()));
    updateControls();
    Q_EMIT runFinished(completed, index);
}

void OptimizerPanel::browseResume()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Continue from checkpoint"), checkpointPath(),
                                                      tr("Checkpoints (*.ckpt);;All files (*)"));
    if (path.isEmpty())
        return;
    if (checkpointPath().isEmpty())
        setCheckpointPath(path); // keep saving where it was saved
    startFromCheckpoint(path);
}

} // namespace loco
