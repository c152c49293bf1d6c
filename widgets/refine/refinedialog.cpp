// SPDX-License-Identifier: GPL-3.0-or-later
#include "refinedialog.h"

#include "refineplot.h"

#include "document/gaitcommands.h"
#include "document/studiodocument.h"
#include "hardware/linkurl.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/robotclient.h"
#include "hardware/trialrunner.h"
#include "qtstring.h"
#include "refine/refinement.h"
#include "refine/refinementrecord.h"
#include "refine/robotrefinement.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

#include <algorithm>

namespace loco {

RefineDialog::RefineDialog(StudioDocument *document, int gaitIndex, const QString &robotUrl, QWidget *parent)
    : QDialog(parent), m_document(document)
{
    const NamedGait &named = document->gaits().at(std::size_t(gaitIndex));
    m_gaitName = named.name;
    m_gait = named.gait;

    m_robot = new QLineEdit(robotUrl, this);
    m_tracker = new QLineEdit(this);
    m_reset = new QCheckBox(this);
    m_trials = new QSpinBox(this);
    m_trials->setRange(2, 200);
    m_trials->setValue(20);
    m_seconds = new QDoubleSpinBox(this);
    m_seconds->setRange(0.5, 600);
    m_seconds->setDecimals(1);
    m_seconds->setValue(m_gait.duration);
    m_method = new QComboBox(this);
    for (RefineMethod m : {RefineMethod::Cmaes, RefineMethod::Bobyqa, RefineMethod::Lipo})
        m_method->addItem(qs(refineMethodName(m)), int(m));
    m_parameters = new QComboBox(this);
    m_parameters->addItem(QString(), int(ParameterSetKind::SharedFrequency));
    m_parameters->addItem(QString(), int(ParameterSetKind::All));
    m_seed = new QSpinBox(this);
    m_seed->setRange(0, 1000000);
    m_seed->setValue(1);

    auto *form = new QFormLayout;
    QWidget *fields[] = {m_robot, m_tracker, m_reset, m_trials, m_seconds, m_method, m_parameters};
    for (int i = 0; i < 7; ++i) {
        m_labels[i] = new QLabel(this);
        form->addRow(m_labels[i], fields[i]);
    }
    m_seedLabel = new QLabel(this);
    form->addRow(m_seedLabel, m_seed);
    m_plot = new RefinePlot(this);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_putBackLabel = new QLabel(this);
    m_putBack = new QPushButton(this);
    auto *putBackRow = new QHBoxLayout;
    putBackRow->addWidget(m_putBackLabel, 1);
    putBackRow->addWidget(m_putBack);
    m_putBackLabel->hide();
    m_putBack->hide();

    m_start = new QPushButton(this);
    m_stop = new QPushButton(this);
    m_resume = new QPushButton(this);
    m_add = new QPushButton(this);
    m_resumeRecord = new QPushButton(this);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    buttons->addButton(m_start, QDialogButtonBox::ActionRole);
    buttons->addButton(m_stop, QDialogButtonBox::ActionRole);
    buttons->addButton(m_resume, QDialogButtonBox::ActionRole);
    buttons->addButton(m_add, QDialogButtonBox::ActionRole);
    buttons->addButton(m_resumeRecord, QDialogButtonBox::ActionRole);
    m_start->setDefault(true);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_plot, 1);
    layout->addLayout(putBackRow);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_start, &QPushButton::clicked, this, &RefineDialog::startRun);
    connect(m_stop, &QPushButton::clicked, this, &RefineDialog::stopRun);
    connect(m_resume, &QPushButton::clicked, this, &RefineDialog::resumeRun);
    connect(m_add, &QPushButton::clicked, this, &RefineDialog::addToProject);
    connect(m_resumeRecord, &QPushButton::clicked, this, [this] {
        const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)
                            + QStringLiteral("/refinements");
        const QString path = QFileDialog::getOpenFileName(this, tr("Resume from a refinement record"), dir,
                                                          tr("Refinement records (*.jsonl)"));
        if (!path.isEmpty())
            resumeFromRecord(path);
    });
    connect(m_putBack, &QPushButton::clicked, this, [this] {
        m_putBackLabel->hide();
        m_putBack->hide();
        if (m_runner)
            m_runner->confirmPutBack();
    });
    retranslate();
    updateButtons();
}

RefineDialog::~RefineDialog()
{
    // The runner stops the robot on cancel; the record keeps what was measured.
    if (m_run && m_run->isRunning())
        m_run->stop();
}

int RefineDialog::trialsDone() const
{
    return m_refinement ? m_refinement->trialsDone() : 0;
}

bool RefineDialog::isRunning() const
{
    return m_connecting || (m_run && m_run->isRunning());
}

void RefineDialog::setStatus(const QString &text)
{
    m_status->setText(text);
}

void RefineDialog::updateButtons()
{
    const bool running = isRunning();
    const bool begun = m_refinement != nullptr;
    for (QWidget *w : std::initializer_list<QWidget *>{m_robot, m_tracker, m_reset, m_trials, m_seconds, m_method,
                                                       m_parameters, m_seed})
        w->setEnabled(!begun);
    m_start->setEnabled(!running && !begun);
    m_resumeRecord->setEnabled(!running && !begun);
    m_stop->setEnabled(running);
    const bool more = begun && m_refinement->trialsDone() < m_refinement->settings().trials;
    m_resume->setEnabled(!running && begun && more && m_run);
    m_add->setEnabled(!running && trialsDone() > 0 && !m_added);
}

void RefineDialog::startRun()
{
    const auto link = LinkUrl::parse(m_robot->text().trimmed());
    if (!link) {
        setStatus(tr("Robot address: %1").arg(qs(link.error().message)));
        return;
    }
    QString poseUrl = m_tracker->text().trimmed();
    if (poseUrl.isEmpty()) {
        if (link->kind != LinkUrl::Kind::Tcp) {
            setStatus(tr("A robot on a serial line has no tracker beside its link: name the tracker."));
            return;
        }
        poseUrl = PoseUrl::besideLink(link->host, link->port).toString();
    }
    auto poses = makePoseSource(poseUrl);
    if (!poses) {
        setStatus(tr("Tracker: %1").arg(qs(poses.error().message)));
        return;
    }
    m_poses = std::move(poses).value();
    m_client = std::make_unique<RobotClient>();
    m_robotName = m_robot->text().trimmed();
    connect(m_client.get(), &RobotClient::connected, this, &RefineDialog::onConnected);
    connect(m_client.get(), &RobotClient::errorOccurred, this, [this](const QString &message) {
        if (m_connecting) {
            m_connecting = false;
            onEnded(false, message);
        }
    });
    m_connecting = true;
    setStatus(tr("Connecting to %1…").arg(m_robotName));
    updateButtons();
    m_client->connectTo(*link);
}

void RefineDialog::onConnected()
{
    if (!m_connecting)
        return;
    m_connecting = false;
    if (m_client->hello().organismHash != m_gait.organismHash) {
        onEnded(false, tr("%1 is robot “%2”; the gait “%3” was made for “%4”.")
                           .arg(m_client->peerName(), qs(m_client->hello().organismName), m_gaitName,
                                qs(m_gait.organismName)));
        return;
    }
    RefineSettings settings;
    settings.method = RefineMethod(m_method->currentData().toInt());
    settings.parameters = ParameterSetKind(m_parameters->currentData().toInt());
    settings.trials = m_trials->value();
    settings.seed = std::uint64_t(m_seed->value());
    m_runSeconds = m_seconds->value();
    settings.step = m_resumeFrom ? m_resumeFrom->header().step : settings.step;
    m_refinement = std::make_unique<Refinement>(m_gait, settings);
    const RefinementHeader header = m_refinement->header(m_robotName.toStdString(), m_runSeconds);
    m_plot->clear();
    if (m_resumeFrom) {
        std::unique_ptr<RefinementRecord> record = std::move(m_resumeFrom);
        Result<void> replayed = m_refinement->replay(record->trials(), m_recordPath.toStdString());
        if (replayed)
            replayed = record->rewrite(header);
        if (!replayed) {
            m_refinement.reset();
            onEnded(false, qs(replayed.error().toString()));
            return;
        }
        for (int i = 0; i < m_refinement->trialsDone(); ++i)
            m_plot->addTrial(i, m_refinement->fitnessHistory()[std::size_t(i)]);
        m_record = std::move(record);
        startTrials();
        return;
    }
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)
                        + QStringLiteral("/refinements");
    QDir().mkpath(dir);
    m_recordPath = dir + QLatin1Char('/')
                   + QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"))
                   + QStringLiteral(".record.jsonl");
    Result<RefinementRecord> record = RefinementRecord::create(m_recordPath.toStdString(), header);
    if (!record) {
        m_refinement.reset();
        onEnded(false, qs(record.error().toString()));
        return;
    }
    m_record = std::make_unique<RefinementRecord>(std::move(record).value());
    startTrials();
}

void RefineDialog::startTrials()
{
    m_runner = std::make_unique<TrialRunner>(*m_client, *m_poses);
    TrialSettings trial;
    trial.seconds = m_runSeconds;
    trial.requestReset = m_reset->isChecked();
    m_run = std::make_unique<RobotRefinement>(*m_refinement, *m_record, *m_runner, m_gait, trial);
    connect(m_runner.get(), &TrialRunner::putBackNeeded, this, [this] {
        m_putBackLabel->setText(tr("Put the robot on its start mark for trial %1.").arg(trialsDone() + 1));
        m_putBackLabel->show();
        m_putBack->show();
    });
    connect(m_runner.get(), &TrialRunner::phaseChanged, this, [this](const QString &phase) {
        setStatus(tr("Trial %1 of %2: %3").arg(trialsDone() + 1).arg(m_refinement->settings().trials).arg(phase));
    });
    connect(m_run.get(), &RobotRefinement::trialRecorded, this, &RefineDialog::onTrialRecorded);
    connect(m_run.get(), &RobotRefinement::finished, this, [this](bool stopped) { onEnded(stopped, QString()); });
    connect(m_run.get(), &RobotRefinement::failed, this, [this](const QString &m) { onEnded(false, m); });
    m_run->start();
    updateButtons();
}

void RefineDialog::onTrialRecorded(int index, double fitness, double dx)
{
    m_plot->addTrial(index, fitness);
    setStatus(tr("Trial %1 of %2: fitness %3 (%4 m); best %5 in trial %6.")
                  .arg(index + 1)
                  .arg(m_refinement->settings().trials)
                  .arg(fitness, 0, 'f', 3)
                  .arg(dx, 0, 'f', 3)
                  .arg(m_refinement->bestFitness().value_or(0), 0, 'f', 3)
                  .arg(m_refinement->bestTrial() + 1));
    updateButtons();
}

void RefineDialog::onEnded(bool stopped, const QString &error)
{
    m_putBackLabel->hide();
    m_putBack->hide();
    if (!error.isEmpty())
        setStatus(tr("Stopped: %1").arg(error));
    else if (stopped)
        setStatus(tr("Stopped after %1 trials; Resume goes on with the next candidate.").arg(trialsDone()));
    else if (m_refinement)
        setStatus(tr("Done: best fitness %1 in trial %2 (the start gait: %3).")
                      .arg(m_refinement->bestFitness().value_or(0), 0, 'f', 3)
                      .arg(m_refinement->bestTrial() + 1)
                      .arg(m_refinement->fitnessHistory().empty() ? 0.0 : m_refinement->fitnessHistory().front(), 0,
                           'f', 3));
    if (!m_refinement) {
        // Nothing began: the form may be used again.
        m_resumeFrom.reset();
        m_run.reset();
        m_runner.reset();
        m_client.reset();
        m_poses.reset();
    }
    updateButtons();
    Q_EMIT runEnded();
}

bool RefineDialog::resumeFromRecord(const QString &path)
{
    if (isRunning() || m_refinement)
        return false;
    Result<RefinementRecord> loaded = RefinementRecord::load(path.toStdString());
    if (!loaded) {
        setStatus(qs(loaded.error().toString()));
        return false;
    }
    const RefinementHeader &h = loaded->header();
    const auto method = refineMethodFromName(h.method);
    const auto set = parameterSetFromName(h.parameterSet);
    if (h.startGaitHash != Refinement::gaitHash(m_gait) || !method || !set) {
        setStatus(tr("%1 is the record of another gait or method; it cannot go on from “%2”.").arg(path, m_gaitName));
        return false;
    }
    m_method->setCurrentIndex(m_method->findData(int(*method)));
    m_parameters->setCurrentIndex(m_parameters->findData(int(*set)));
    m_seed->setValue(int(h.seed));
    m_trials->setValue(std::max(m_trials->value(), std::max(h.trials, int(loaded->trials().size()) + 1)));
    m_seconds->setValue(h.seconds);
    if (!h.robot.empty())
        m_robot->setText(qs(h.robot));
    m_resumeFrom = std::make_unique<RefinementRecord>(std::move(loaded).value());
    m_recordPath = path;
    startRun();
    return true;
}

void RefineDialog::stopRun()
{
    if (m_connecting) {
        m_connecting = false;
        m_client->disconnectFromRobot();
        onEnded(true, QString());
        return;
    }
    if (m_run)
        m_run->stop();
}

void RefineDialog::resumeRun()
{
    if (!m_run || m_run->isRunning())
        return;
    m_added = false;
    m_run->start();
    updateButtons();
}

void RefineDialog::addToProject()
{
    if (!m_refinement || trialsDone() == 0)
        return;
    const QString name = tr("%1 (refined)").arg(m_gaitName);
    NamedGait gait{name, m_refinement->refinedGait(m_robotName.toStdString(), m_runSeconds)};
    m_document->undoStack()->push(
        new AddGaitCommand(m_document, std::move(gait), [name] { return tr("Add refined gait “%1”").arg(name); }));
    m_added = true;
    updateButtons();
}

void RefineDialog::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QDialog::changeEvent(event);
}

void RefineDialog::retranslate()
{
    setWindowTitle(tr("Refine “%1” on the robot").arg(m_gaitName));
    m_labels[0]->setText(tr("Robot:"));
    m_labels[1]->setText(tr("Tracker:"));
    m_labels[2]->setText(tr("Put back:"));
    m_labels[3]->setText(tr("Trials:"));
    m_labels[4]->setText(tr("Seconds per trial:"));
    m_labels[5]->setText(tr("Method:"));
    m_labels[6]->setText(tr("Parameters:"));
    m_seedLabel->setText(tr("Seed:"));
    m_tracker->setPlaceholderText(tr("beside the robot's link (its port + 1)"));
    m_reset->setText(tr("by a reset request (robots started with --allow-reset)"));
    m_parameters->setItemText(0, tr("shared frequency, amplitude and phase per module"));
    m_parameters->setItemText(1, tr("every parameter"));
    m_putBack->setText(tr("Robot is back"));
    m_start->setText(tr("Start"));
    m_stop->setText(tr("Stop"));
    m_resume->setText(tr("Resume"));
    m_add->setText(tr("Add to project"));
    m_resumeRecord->setText(tr("Resume from record…"));
    m_plot->retranslate();
    if (m_status->text().isEmpty())
        setStatus(tr("Trial 1 runs the gait as it is; each later trial a candidate. Every trial is recorded."));
}

} // namespace loco
