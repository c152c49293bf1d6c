#include "optimizerpanel.h"

#include "verticalscrollarea.h"
#include "optimizationform.h"
#include "optimizationjob.h"
#include "progressplot.h"
#include "studiodocument.h"

#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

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
    connect(m_form, &OptimizationForm::physicsChanged, this, &OptimizerPanel::physicsChanged);
    m_start = new QPushButton(this);
    m_start->setObjectName(QStringLiteral("startButton"));
    m_pause = new QPushButton(this);
    m_pause->setObjectName(QStringLiteral("pauseButton"));
    m_resume = new QPushButton(this);
    m_resume->setObjectName(QStringLiteral("resumeButton"));
    m_stop = new QPushButton(this);
    m_stop->setObjectName(QStringLiteral("stopButton"));
    m_continue = new QPushButton(this);
    m_continue->setObjectName(QStringLiteral("continueButton"));
    auto *buttons = new QHBoxLayout;
    for (QPushButton *b : {m_start, m_pause, m_resume, m_stop})
        buttons->addWidget(b);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("progressBar"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setTextVisible(true);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("statusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextFormat(Qt::RichText); // messages are escaped; errors are coloured
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    // The form scrolls on a short screen; Start, the progress bar and the
    // status stay in view under it.
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new VerticalScrollArea(m_form, this), 1);
    layout->addLayout(buttons);
    layout->addWidget(m_continue, 0, Qt::AlignLeft);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);

    connect(m_start, &QPushButton::clicked, this, &OptimizerPanel::start);
    connect(m_pause, &QPushButton::clicked, this, &OptimizerPanel::pause);
    connect(m_resume, &QPushButton::clicked, this, &OptimizerPanel::resume);
    connect(m_stop, &QPushButton::clicked, this, &OptimizerPanel::stop);
    connect(m_continue, &QPushButton::clicked, this, &OptimizerPanel::browseResume);
}

void OptimizerPanel::retranslate()
{
    m_start->setText(tr("&Start"));
    m_pause->setText(tr("&Pause"));
    m_pause->setToolTip(tr("Finish the current iteration, then hold; the run stays in memory "
                           "(and in the checkpoint file, if one is set)"));
    m_resume->setText(tr("&Resume"));
    m_resume->setToolTip(tr("Continue the paused run"));
    m_stop->setText(tr("S&top"));
    m_stop->setToolTip(tr("End the run after the current iteration and add its best gait to the project"));
    m_continue->setText(tr("Continue from checkpoint…"));
    updateControls();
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
        connect(m_document, &QObject::destroyed, this, &OptimizerPanel::updateControls);
    }
    updateControls();
}

void OptimizerPanel::setProgressPlot(ProgressPlot *plot)
{
    m_plot = plot;
    m_plotRun = -1;
}

OptimizationRequest OptimizerPanel::settings() const
{
    return m_form->settings();
}

void OptimizerPanel::setSettings(const OptimizationRequest &settings)
{
    m_form->setSettings(settings);
}

void OptimizerPanel::setTrainingScenarios(const std::vector<FailureScenario> &scenarios)
{
    m_form->setTrainingScenarios(scenarios);
}

void OptimizerPanel::clearTrainingScenarios()
{
    m_form->clearTrainingScenarios();
}

QString OptimizerPanel::statusText() const
{
    return m_status->text();
}

void OptimizerPanel::resetForNewDocument()
{
    m_series.reset(); // no further repeats, and no result for the new project
    if (jobActive()) {
        m_dropResult = true;
        stop();
    }
    m_status->clear();
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->resetFormat();
    clearTrainingScenarios();
}

void OptimizerPanel::setCheckpointPath(const QString &path)
{
    m_form->setCheckpointPath(path);
}

QString OptimizerPanel::checkpointPath() const
{
    return m_form->checkpointPath();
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
    m_start->setEnabled(!active && organismOk);
    m_start->setToolTip(!why.isEmpty() ? tr("Cannot start: %1").arg(why)
                        : active       ? tr("A run is in progress")
                                       : tr("Optimize the robot's gait with these settings"));
    m_continue->setEnabled(!active && organismOk);
    m_continue->setToolTip(!why.isEmpty() ? tr("Cannot continue: %1").arg(why)
                                          : tr("Continue a run saved in a checkpoint file, for this robot"));
    m_pause->setEnabled(state == OptimizationJob::State::Running);
    m_resume->setEnabled(state == OptimizationJob::State::Pausing || state == OptimizationJob::State::Paused);
    m_stop->setEnabled(state == OptimizationJob::State::Running || state == OptimizationJob::State::Pausing
                       || state == OptimizationJob::State::Paused);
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
    m_status->setText(error ? QStringLiteral("<span style='color:#b00020'>%1</span>").arg(text.toHtmlEscaped())
                            : text.toHtmlEscaped());
    if (error)
        Q_EMIT errorOccurred(text);
}

bool OptimizerPanel::start()
{
    if (isRunning())
        return false;
    const OptimizationRequest s = settings();
    m_series.reset();
    if (m_form->repeats() > 1) {
        m_series.emplace(s, m_form->repeats());
        m_seriesName = nextRunName(s);
        m_plotSpread = -1; // made with the first repeat's job, once the settings proved valid
    }
    const bool started = startJob(s, QString());
    if (!started)
        m_series.reset();
    return started;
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
    setSettings(*s);
    return startJob(*s, path);
}

bool OptimizerPanel::startJob(const OptimizationRequest &settings, const QString &restorePath)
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
    m_job = std::move(job); // the previous job has finished; its thread is joined here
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
    if (m_series && m_plot && m_plotSpread < 0)
        m_plotSpread = m_plot->addSpread(m_seriesName, tr("%1, seeds %2 – %3")
                                                           .arg(settings.shortName())
                                                           .arg(settings.seed)
                                                           .arg(settings.seed + std::uint64_t(m_series->count()) - 1));
    m_runName = m_series ? tr("%1 seed %2").arg(m_seriesName).arg(settings.seed) : nextRunName(settings);
    m_plotRun = m_plot ? m_plot->addHistory(m_runName, j->settingsText(), j->history(), m_series ? m_plotSpread : -1) : -1;
    const RunBudget budget = settings.budget();
    m_progress->setRange(0, budget.iterations > 0 ? budget.iterations : static_cast<int>(budget.evaluations));
    m_progress->setValue(0);
    m_progress->setFormat(tr("Starting…"));
    if (m_series)
        showStatus(tr("Running %1: run %2 of %3 (seed %4)…")
                       .arg(m_seriesName)
                       .arg(m_series->finishedCount() + 1)
                       .arg(m_series->count())
                       .arg(settings.seed));
    else
        showStatus(restorePath.isEmpty() ? tr("Running %1…").arg(m_runName)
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
    if (m_series && !jobActive())
        finishSeries(false); // between two repeats: the next one does not start
    else if (m_job)
        m_job->stop();
}

namespace {

QString duration(double seconds)
{
    const long long s = std::llround(std::max(0.0, seconds));
    if (s < 1)
        return OptimizerPanel::tr("< 1 s");
    if (s < 60)
        return OptimizerPanel::tr("%1 s").arg(s);
    if (s < 3600)
        return OptimizerPanel::tr("%1 min %2 s").arg(s / 60).arg(s % 60);
    return OptimizerPanel::tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

} // namespace

void OptimizerPanel::onProgress(const ProgressRecord &record)
{
    if (m_dropResult)
        return; // a run of the project that was closed, winding down
    const RunBudget budget = m_job->settings().budget();
    QString text;
    if (budget.iterations > 0) {
        m_progress->setValue(std::min(record.iteration, budget.iterations));
        text = tr("Iteration %1 of %2").arg(record.iteration).arg(budget.iterations);
    } else {
        m_progress->setValue(static_cast<int>(std::min(record.trueEvaluations, budget.evaluations)));
        text = tr("%1 of %2 true evaluations").arg(record.trueEvaluations).arg(budget.evaluations);
    }
    if (record.remainingSeconds > 0)
        text += tr(" · %1 left").arg(duration(record.remainingSeconds));
    if (m_series)
        text = tr("Run %1 of %2 · %3").arg(m_series->finishedCount() + 1).arg(m_series->count()).arg(text);
    m_progress->setFormat(text);
    if (m_job->state() == OptimizationJob::State::Running)
        showStatus(tr("Best %1 · mean %2 · %3 true, %4 estimated evaluations · %5")
                       .arg(record.bestFitness, 0, 'g', 5)
                       .arg(record.meanFitness, 0, 'g', 5)
                       .arg(record.trueEvaluations)
                       .arg(record.estimatedEvaluations)
                       .arg(duration(record.elapsedSeconds)));
    if (m_plot && m_plotRun >= 0)
        m_plot->appendRecord(m_plotRun, record);
}

void OptimizerPanel::onFinished(bool completed)
{
    if (m_dropResult) {
        m_dropResult = false;
        m_series.reset();
        updateControls();
        Q_EMIT runFinished(false, -1);
        return;
    }
    if (m_series) {
        m_series->record(m_job->bestGait());
        if (completed && !m_runFailed && m_series->hasNext()) {
            // Not from inside the finished job's signal: starting replaces (destroys) that job.
            QMetaObject::invokeMethod(this, &OptimizerPanel::startNextRepeat, Qt::QueuedConnection);
            return;
        }
        finishSeries(completed && !m_runFailed && !m_series->hasNext());
        return;
    }
    int index = -1;
    const auto &best = m_job->bestGait();
    if (best && m_document)
        index = m_document->addGait({m_runName, *best});
    if (m_plot)
        m_plot->replotNow();
    const int iterations = m_job->history().empty() ? 0 : m_job->history().back().iteration;
    const long long evaluations = m_job->history().empty() ? 0 : m_job->history().back().trueEvaluations;
    if (best && best->fitness) {
        const QString summary = tr("best fitness %1 after %2 iterations, %3 true evaluations; added as \"%4\"")
                                    .arg(*best->fitness, 0, 'g', 6)
                                    .arg(iterations)
                                    .arg(evaluations)
                                    .arg(m_runName);
        if (!m_runFailed) // keep a failure's message
            showStatus(completed ? tr("Finished: %1.").arg(summary) : tr("Stopped: %1.").arg(summary));
    } else if (!m_runFailed) {
        showStatus(tr("Stopped before the first iteration."));
    }
    if (completed)
        m_progress->setValue(m_progress->maximum());
    m_progress->setFormat(completed ? tr("Done") : tr("Stopped at iteration %1").arg(iterations));
    updateControls();
    Q_EMIT runFinished(completed, index);
}

void OptimizerPanel::startNextRepeat()
{
    if (m_series && !startJob(m_series->next(), QString()))
        finishSeries(false);
}

void OptimizerPanel::finishSeries(bool completed)
{
    const RepeatSeries series = *m_series;
    m_series.reset();
    int index = -1;
    const auto best = series.bestGait();
    if (best && m_document)
        index = m_document->addGait({m_seriesName, *best});
    if (m_plot)
        m_plot->replotNow();
    if (!m_runFailed) {
        const QString summary = series.summary();
        showStatus(best ? (completed ? tr("Finished %1: %2; the best run's gait was added.").arg(m_seriesName, summary)
                                     : tr("Stopped %1: %2; the best run's gait was added.").arg(m_seriesName, summary))
                        : tr("Stopped before the first iteration."));
    }
    if (completed)
        m_progress->setValue(m_progress->maximum());
    m_progress->setFormat(completed ? tr("Done: %n run(s)", nullptr, series.finishedCount())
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
