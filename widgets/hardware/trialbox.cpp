// SPDX-License-Identifier: GPL-3.0-or-later
#include "trialbox.h"

#include "trialprediction.h"

#include "hardware/linkurl.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/robotclient.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace loco {

namespace {

constexpr double kDefaultSeconds = 10;
constexpr double kRatioFloor = 1e-4; // m: a prediction this small makes no ratio

} // namespace

TrialBox::TrialBox(QSettings &settings, QWidget *parent) : QGroupBox(parent), m_settings(settings)
{
    setObjectName(QStringLiteral("trialBox"));
    m_poseLabel = new QLabel(this);
    m_poseFrom = new QLineEdit(this);
    m_poseFrom->setObjectName(QStringLiteral("poseFrom"));
    m_poseFrom->setText(m_settings.value(QLatin1String(kPoseFromKey)).toString());
    m_poseLabel->setBuddy(m_poseFrom);
    connect(m_poseFrom, &QLineEdit::editingFinished, this, [this] {
        m_settings.setValue(QLatin1String(kPoseFromKey), m_poseFrom->text().trimmed());
    });
    m_secondsLabel = new QLabel(this);
    m_seconds = new QDoubleSpinBox(this);
    m_seconds->setRange(0.5, 600);
    m_seconds->setDecimals(1);
    m_seconds->setValue(m_settings.value(QLatin1String(kSecondsKey), kDefaultSeconds).toDouble());
    m_secondsLabel->setBuddy(m_seconds);
    connect(m_seconds, &QDoubleSpinBox::valueChanged, this,
            [this](double s) { m_settings.setValue(QLatin1String(kSecondsKey), s); });
    m_trial = new QPushButton(this);
    m_trial->setObjectName(QStringLiteral("trialButton"));
    connect(m_trial, &QPushButton::clicked, this, [this] {
        if (isRunning())
            cancel();
        else
            runTrial();
    });
    m_readOut = new QLabel(this);
    m_readOut->setObjectName(QStringLiteral("trialReadOut"));
    m_readOut->setWordWrap(true);
    m_readOut->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *form = new QFormLayout;
    form->addRow(m_poseLabel, m_poseFrom);
    form->addRow(m_secondsLabel, m_seconds);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_trial);
    layout->addWidget(m_readOut);
    retranslate();
}

TrialBox::~TrialBox()
{
    // The runner stops a moving robot; it goes before the source it reads.
    m_runner.reset();
    m_poses.reset();
}

void TrialBox::setClient(RobotClient *client, const QString &linkUrl)
{
    if (client != m_client) {
        m_runner.reset();
        m_poses.reset();
        m_resetAllowed.reset(); // another robot, another answer
        if (m_dialog)
            m_dialog->close();
    }
    m_client = client;
    m_linkUrl = linkUrl;
    updateControls();
}

void TrialBox::setRobotGait(const std::optional<Gait> &gait, const QString &name, const std::optional<Organism> &organism)
{
    m_gait = gait;
    m_gaitName = name;
    m_organism = organism;
    updateControls();
}

void TrialBox::setBlocked(bool blocked, const QString &why)
{
    m_blocked = blocked;
    m_blockedWhy = why;
    updateControls();
}

QString TrialBox::poseUrl() const
{
    const QString typed = m_poseFrom->text().trimmed();
    if (!typed.isEmpty())
        return typed;
    const auto link = LinkUrl::parse(m_linkUrl);
    if (link && link->kind == LinkUrl::Kind::Tcp)
        return PoseUrl::besideLink(link->host, link->port).toString();
    return {};
}

QString TrialBox::readOut() const
{
    return m_readOut->text();
}

bool TrialBox::isRunning() const
{
    return m_runner && m_runner->isRunning();
}

void TrialBox::runTrial()
{
    if (isRunning() || !m_client || !m_client->isConnected() || !m_gait || !m_organism)
        return;
    // Ask the robot for a reset first; a robot that takes none says so once
    // (nack 22) and is put back by hand from then on.
    start(m_resetAllowed.value_or(true));
}

void TrialBox::start(bool reset)
{
    const QString url = poseUrl();
    auto made = makePoseSource(url);
    if (!made) {
        Q_EMIT statusChanged(tr("Pose from: %1").arg(QString::fromStdString(made.error().message)), true);
        return;
    }
    m_runner.reset();
    m_poses = std::move(*made);
    m_runner = std::make_unique<TrialRunner>(*m_client, *m_poses);
    connect(m_runner.get(), &TrialRunner::putBackNeeded, this, &TrialBox::askPutBack);
    connect(m_runner.get(), &TrialRunner::resetRefused, this, [this] {
        m_resetAllowed = false;
        m_retryByHand = true;
    });
    connect(m_runner.get(), &TrialRunner::trialFinished, this, &TrialBox::onFinished);
    connect(m_runner.get(), &TrialRunner::trialFailed, this, &TrialBox::onFailed);
    connect(m_runner.get(), &TrialRunner::phaseChanged, this, [this](const QString &) { updateControls(); });

    TrialSettings settings;
    settings.seconds = m_seconds->value();
    settings.requestReset = reset;
    m_record.reset();
    m_prediction = std::make_unique<TrialPrediction>(*m_organism, *m_gait, settings.seconds);
    connect(m_prediction.get(), &TrialPrediction::finished, this, &TrialBox::showReadOut);
    m_prediction->start();
    const std::string json = gaitToJson(*m_gait);
    Q_EMIT trialStarted();
    Q_EMIT statusChanged(tr("Trial of “%1” for %2 s, poses from %3…").arg(m_gaitName).arg(settings.seconds).arg(url), false);
    m_runner->run(QByteArray(json.data(), qsizetype(json.size())), *m_gait, settings);
    updateControls();
}

void TrialBox::askPutBack()
{
    if (m_dialog)
        m_dialog->close();
    // Not modal-blocking: the link and the tracker go on while the user walks to the robot.
    m_dialog = new QMessageBox(QMessageBox::Question, tr("Put the robot back"),
                               tr("Put the robot on its start mark, facing forward, then press OK to run “%1”.")
                                   .arg(m_gaitName),
                               QMessageBox::Ok | QMessageBox::Cancel, this);
    m_dialog->setObjectName(QStringLiteral("putBackDialog"));
    m_dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(m_dialog, &QMessageBox::finished, this, [this](int result) {
        if (!m_runner)
            return;
        if (result == QMessageBox::Ok)
            m_runner->confirmPutBack();
        else
            m_runner->cancel();
    });
    m_dialog->open();
}

void TrialBox::cancel()
{
    if (m_runner)
        m_runner->cancel();
}

void TrialBox::onFinished(const TrialRecord &record)
{
    m_record = record;
    Q_EMIT trialMeasured(*m_gait, record.motion.dx);
    showReadOut();
    updateControls();
}

void TrialBox::onFailed(const QString &message)
{
    if (m_retryByHand) {
        // The robot takes no reset: the same trial, put back by hand.
        m_retryByHand = false;
        QTimer::singleShot(0, this, [this] { start(false); });
        return;
    }
    m_prediction.reset();
    Q_EMIT statusChanged(tr("Trial failed: %1").arg(message), true);
    updateControls();
}

// Once both the trial and its prediction are in.
void TrialBox::showReadOut()
{
    if (!m_record || !m_prediction || !m_prediction->isDone())
        return;
    m_lastRobotDx = m_record->motion.dx;
    m_lastSimDx = m_prediction->result().motion.dx;
    m_hasReadOut = true;
    const double endTime = m_record->seconds;
    m_record.reset();
    m_prediction.reset();
    retranslate();
    Q_EMIT readOutChanged(m_readOut->text(), endTime);
    Q_EMIT statusChanged(tr("Trial done: %1").arg(m_readOut->text()), false);
}

void TrialBox::updateControls()
{
    const bool running = isRunning();
    m_trial->setText(running ? tr("Cancel trial") : tr("T&rial"));
    QString why;
    if (!m_client || !m_client->isConnected())
        why = tr("Connect to a robot first.");
    else if (!m_gait || !m_organism)
        why = tr("Push a gait first: a trial runs the gait the robot holds.");
    else if (m_blocked)
        why = m_blockedWhy;
    else if (poseUrl().isEmpty())
        why = tr("Name a pose source: a robot on a serial line has no tracker beside its link.");
    m_trial->setEnabled(running || why.isEmpty());
    m_trial->setToolTip(running ? tr("Stop the robot and drop this trial")
                        : why.isEmpty()
                            ? tr("Put the robot back, run “%1” for the seconds below, measure it by its tracker and "
                                 "record the Δx")
                                  .arg(m_gaitName)
                            : why);
    m_poseFrom->setEnabled(!running);
    m_seconds->setEnabled(!running);
}

void TrialBox::retranslate()
{
    setTitle(tr("Trial"));
    m_poseLabel->setText(tr("Pose &from:"));
    m_poseFrom->setPlaceholderText(tr("beside the link (its port + 1)"));
    m_poseFrom->setToolTip(tr("The tracker: tcp://HOST:PORT or udp://HOST:PORT, one 't x y heading' line per "
                              "pose (docs/pose-source.md)"));
    m_secondsLabel->setText(tr("Seconds:"));
    if (m_hasReadOut) {
        const QLocale locale;
        QString text = tr("robot %1 m, simulator %2 m")
                           .arg(locale.toString(m_lastRobotDx, 'f', 2), locale.toString(m_lastSimDx, 'f', 2));
        if (std::fabs(m_lastSimDx) >= kRatioFloor)
            text = tr("%1: %2 %").arg(text, locale.toString(qRound(100 * m_lastRobotDx / m_lastSimDx)));
        m_readOut->setText(text);
    } else {
        m_readOut->setText(tr("No trial yet."));
    }
    updateControls();
}

void TrialBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

} // namespace loco
