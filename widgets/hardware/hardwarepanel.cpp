// SPDX-License-Identifier: GPL-3.0-or-later
#include "hardwarepanel.h"

#include "jobs/signalsjob.h"
#include "robotinfoview.h"
#include "robotresultbutton.h"
#include "hardwarestatusline.h"
#include "hardware/setpointstreamer.h"
#include "document/studiodocument.h"
#include "telemetryplot.h"
#include "trialbox.h"

#include "hardware/linkurl.h"
#include "hardware/pairingstore.h"
#include "hardware/robotclient.h"
#include "hardware/uploadassembler.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <span>

namespace loco {

namespace {

constexpr int kOscillatorStartDelayMs = 200; // every module starts on the same robot tick
constexpr double kMinSimulationSeconds = 30;
const char *const kDefaultUrl = "tcp://127.0.0.1:7700";

} // namespace

QByteArray HardwarePanel::gaitBytes(const Gait &gait)
{
    const std::string json = gaitToJson(gait);
    return QByteArray(json.data(), static_cast<qsizetype>(json.size()));
}

std::string HardwarePanel::gaitSha(const QByteArray &bytes)
{
    return toHex(sha256Of(
        std::span(reinterpret_cast<const std::uint8_t *>(bytes.constData()), static_cast<std::size_t>(bytes.size()))));
}

bool HardwarePanel::moving(std::uint8_t state)
{
    return state == std::uint8_t(RobotState::Armed) || state == std::uint8_t(RobotState::Running) ||
           state == std::uint8_t(RobotState::Streaming);
}

HardwarePanel::HardwarePanel(StudioDocument *document, QSettings &settings, QWidget *parent)
    : QWidget(parent), m_document(document), m_settings(settings), m_streamer(new SetpointStreamer(this))
{
    m_linkBox = new QGroupBox(this);
    m_urlLabel = new QLabel(m_linkBox);
    m_url = new QComboBox(m_linkBox);
    m_url->setObjectName(QStringLiteral("hardwareUrl"));
    m_url->setEditable(true);
    m_url->setInsertPolicy(QComboBox::NoInsert);
    m_url->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    m_url->addItems(m_settings.value(QLatin1String(kRecentUrlsKey)).toStringList());
    m_url->setCurrentText(m_settings.value(QLatin1String(kUrlKey), QLatin1String(kDefaultUrl)).toString());
    m_urlLabel->setBuddy(m_url);
    connect(m_url->lineEdit(), &QLineEdit::returnPressed, this, [this] {
        if (!m_wanted)
            connectToRobot();
    });
    m_connect = new QPushButton(m_linkBox);
    connect(m_connect, &QPushButton::clicked, this, [this] {
        if (m_wanted)
            disconnectFromRobot();
        else
            connectToRobot();
    });
    m_pair = new QPushButton(m_linkBox);
    m_pair->setObjectName(QStringLiteral("pairButton"));
    connect(m_pair, &QPushButton::clicked, this, &HardwarePanel::pairDialog);
    m_status = new HardwareStatusLine(m_linkBox);
    m_status->setObjectName(QStringLiteral("hardwareStatus"));
    connect(m_status, &HardwareStatusLine::said, this, &HardwarePanel::statusChanged);
    auto *urlRow = new QHBoxLayout;
    urlRow->addWidget(m_urlLabel);
    urlRow->addWidget(m_url, 1);
    urlRow->addWidget(m_connect);
    urlRow->addWidget(m_pair);
    auto *linkLayout = new QVBoxLayout(m_linkBox);
    linkLayout->addLayout(urlRow);
    linkLayout->addWidget(m_status);

    m_robotBox = new RobotInfoView(this);

    m_gaitBox = new QGroupBox(this);
    m_gaitLabel = new QLabel(m_gaitBox);
    m_gaitLabel->setWordWrap(true);
    m_push = new QPushButton(m_gaitBox);
    connect(m_push, &QPushButton::clicked, this, &HardwarePanel::pushCurrentGait);
    m_progress = new QProgressBar(m_gaitBox);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_start = new QPushButton(m_gaitBox);
    connect(m_start, &QPushButton::clicked, this, &HardwarePanel::startGait);
    m_stop = new QPushButton(m_gaitBox);
    connect(m_stop, &QPushButton::clicked, this, &HardwarePanel::stopGait);
    m_estopAction = new QAction(this);
    m_estopAction->setObjectName(QStringLiteral("emergencyStop"));
    m_estopAction->setShortcut(QKeySequence(Qt::Key_Escape));
    m_estopAction->setShortcutContext(Qt::WindowShortcut);
    connect(m_estopAction, &QAction::triggered, this, &HardwarePanel::emergencyStop);
    addAction(m_estopAction); // Esc works in this panel's window even before MainWindow adds it
    m_estopButton = new QToolButton(m_gaitBox);
    m_estopButton->setDefaultAction(m_estopAction);
    m_estopButton->setToolButtonStyle(Qt::ToolButtonTextOnly);
    m_estopButton->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    m_estopButton->setMinimumHeight(36);
    // Red whatever the style, so it is found without reading.
    m_estopButton->setStyleSheet(QStringLiteral(
        "QToolButton { background: #c62828; color: white; font-weight: bold; border: 1px solid #7f0000;"
        " border-radius: 3px; padding: 4px 12px; }"
        "QToolButton:disabled { background: #e8b4b4; color: #f8eaea; border-color: #c99; }"));
    auto *pushRow = new QHBoxLayout;
    pushRow->addWidget(m_push);
    pushRow->addWidget(m_progress, 1);
    auto *runRow = new QHBoxLayout;
    runRow->addWidget(m_start);
    runRow->addWidget(m_stop);
    runRow->addWidget(m_estopButton, 1);
    auto *gaitLayout = new QVBoxLayout(m_gaitBox);
    gaitLayout->addWidget(m_gaitLabel);
    gaitLayout->addLayout(pushRow);
    gaitLayout->addLayout(runRow);
    m_record = new RobotResultButton(m_document, m_gaitBox);
    gaitLayout->addWidget(m_record);
    setUpAdaptation();

    m_trialBox = new TrialBox(m_settings, this);
    // A trial's Δx goes into the document as the manual button's does: one undo step.
    connect(m_trialBox, &TrialBox::trialMeasured, m_record, [this](const Gait &, double dx) { m_record->record(dx); });
    connect(m_trialBox, &TrialBox::trialStarted, this, [this] { m_plot->clearRobot(); });
    connect(m_trialBox, &TrialBox::statusChanged, this, [this](const QString &text, bool error) {
        setStatus([text] { return text; }, error ? Tone::Error : Tone::Normal);
    });

    m_plot = new TelemetryPlot(this);
    connect(m_trialBox, &TrialBox::readOutChanged, m_plot, &TelemetryPlot::markTrial);
    // One column, every text at its full wrapped height and the plot at
    // least as tall as its axes and legend need; the dock scrolls the whole
    // (a laptop's short dock neither cuts a message nor squeezes the plot).
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_linkBox);
    layout->addWidget(m_robotBox);
    layout->addWidget(m_gaitBox);
    layout->addWidget(m_trialBox);
    layout->addWidget(m_plot, 1);

    connect(m_document, &StudioDocument::organismChanged, this, &HardwarePanel::checkOrganism);
    connect(m_document, &StudioDocument::gaitsChanged, this, &HardwarePanel::updateControls);
    connect(m_document, &StudioDocument::currentGaitChanged, this, &HardwarePanel::updateControls);
    connect(m_document, &StudioDocument::documentReplaced, this, &HardwarePanel::forgetDocumentRuns);
    retranslate();
    setStatus([] { return tr("Not connected."); });
    checkOrganism();
}

HardwarePanel::~HardwarePanel()
{
    // The robot must not keep walking on a gait nobody streams any more;
    // its heartbeat watchdog would stop it, this is sooner.
    if (mayCommand() && moving(m_telemetry.state))
        m_client->stop();
    m_streamer->stop();
    // Before our child widgets go: a closing link still reports, and
    // nothing of this panel may hear it.
    m_trialBox->setClient(nullptr, {}); // its runner stops a trial on this client, then lets go of it
    if (m_client) {
        disconnect(m_client, nullptr, this, nullptr);
        delete m_client;
        m_client = nullptr;
    }
    // m_simJob's destructor cancels and joins its thread.
}

bool HardwarePanel::isConnected() const
{
    return m_linkUp;
}

bool HardwarePanel::isSimulating() const
{
    return m_simJob && m_simJob->isRunning();
}

QString HardwarePanel::gaitText() const
{
    return m_gaitLabel->text();
}

QString HardwarePanel::statusText() const
{
    return m_status->text();
}

QString HardwarePanel::robotInfoText() const
{
    return m_robotBox->infoText();
}

QString HardwarePanel::organismCheckText() const
{
    return m_robotBox->checkText();
}

QString HardwarePanel::robotStateText() const
{
    return m_robotBox->stateText();
}

void HardwarePanel::setStatus(HardwareStatusLine::Message message, Tone tone)
{
    m_status->say(std::move(message), tone);
}

void HardwarePanel::checkOrganism()
{
    m_matches = m_robotBox->setRobot(m_hello, m_document->organism());
    updateControls();
}

void HardwarePanel::pushCurrentGait()
{
    const auto scene = m_document->playedScene();
    if (!m_client || !m_linkUp || m_uploading || !scene)
        return;
    if (!mayCommand()) {
        // A keyed robot refuses every frame of the upload: say what to do instead of sending them.
        setStatus(pairFirst(), Tone::Warning);
        return;
    }
    if (isAdapting()) {
        pushLibrary();
        return;
    }
    // The user's choice goes to the robot, also a gait made for another one:
    // the robot's own check refuses it and says why.
    const NamedGait &named = scene->chosen();
    m_pushing = named.gait;
    m_pushingName = named.name;
    m_uploading = true;
    const QByteArray bytes = gaitBytes(named.gait);
    m_progress->setRange(0, static_cast<int>(bytes.size()));
    m_progress->setValue(0);
    setStatus([gait = named.name, size = static_cast<int>(bytes.size()), peer = m_client->peerName()] {
        return tr("Pushing “%1” (%n byte(s)) to %2…", nullptr, size).arg(gait).arg(peer);
    });
    m_client->uploadGait(bytes);
    m_lastTold = tr("upload “%1”").arg(named.name);
    // The simulator's run of the same gait is what the telemetry is compared with.
    if (!scene->refused)
        simulate(*scene);
    else
        m_plot->clearSimulation();
    updateControls();
}

void HardwarePanel::simulate(const PlayedScene &scene)
{
    m_simJob.reset(); // a stale run: cancelled and joined (it checks often)
    const double seconds = std::max(kMinSimulationSeconds, scene.gait.gait.duration);
    m_simJob = std::make_unique<SignalsJob>(scene.organism, scene.gait.gait, scene.failures, seconds);
    SignalsJob *job = m_simJob.get();
    const QString name = scene.gait.name;
    connect(job, &SignalsJob::finished, this, [this, job, name] { m_plot->setSimulation(job->trajectory(), name); });
    connect(job, &SignalsJob::failed, this, [this](const QString &message) {
        m_plot->clearSimulation();
        setStatus([message] { return tr("Could not simulate the gait for comparison: %1").arg(message); }, Tone::Warning);
    });
    job->start();
}

// Another document: its robot has not run yet, nothing of the old one's
// telemetry or comparison stays. The link and what the robot holds stay.
void HardwarePanel::forgetDocumentRuns()
{
    m_simJob.reset();
    m_plot->clearRobot();
    m_plot->clearSimulation();
    updateControls();
}

void HardwarePanel::startGait()
{
    if (!m_client || !m_linkUp || !m_robotGait)
        return;
    if (!mayCommand()) {
        setStatus(pairFirst(), Tone::Warning);
        return;
    }
    m_plot->clearRobot();
    m_startPending = true;
    if (m_robotGait->kind == CpgKind::Sine) {
        m_client->start(StartMode::Oscillators, kOscillatorStartDelayMs);
        m_lastTold = tr("start “%1”").arg(m_robotGaitName);
        setStatus([gait = m_robotGaitName] { return tr("Starting “%1” on the modules' oscillators…").arg(gait); });
    } else {
        if (!m_streamer->prepare(m_client, *m_robotGait)) {
            m_startPending = false;
            setStatus([] { return tr("The gait's parameters do not make a CPG."); }, Tone::Error);
            return;
        }
        if (m_robotGait->kind == CpgKind::FbNonlinear)
            m_client->requestTelemetry(kFeedbackTelemetryHz);
        m_client->start(StartMode::Streaming, 0, m_streamer->periodUs());
        m_lastTold = tr("start “%1”, then its streamed setpoints").arg(m_robotGaitName);
        setStatus([gait = m_robotGaitName, rate = m_streamer->rateHz()] {
            return tr("Starting “%1”, streamed at %2 Hz…").arg(gait).arg(rate);
        });
    }
    updateControls();
}

void HardwarePanel::stopGait()
{
    if (!m_client || !m_linkUp)
        return;
    if (!mayCommand()) {
        setStatus(pairFirst(), Tone::Warning);
        return;
    }
    m_streamer->stop();
    m_startPending = false;
    m_client->stop();
    m_lastTold = tr("stop");
    setStatus([] { return tr("Stopping…"); });
    updateControls();
}

void HardwarePanel::emergencyStop()
{
    if (m_client && m_wanted && !m_linkUp) {
        // Reconnecting: it goes out first thing when the link is back.
        m_estopPending = true;
        setStatus(afterLostNote([] { return tr("Emergency stop: the link is down; it is sent the moment the link is back."); }),
                  Tone::Warning);
        return;
    }
    if (!m_client || !m_linkUp)
        return;
    m_streamer->stop();
    m_startPending = false;
    m_client->emergencyStop();
    m_lastTold = tr("emergency stop");
    setStatus([peer = m_client->peerName()] { return tr("Emergency stop sent to %1.").arg(peer); }, Tone::Warning);
    updateControls();
}

void HardwarePanel::onAcked(MessageType type)
{
    if (type == MessageType::AuthCheck && m_pairing) {
        const std::string robot = m_client->hello().robotId;
        if (const auto stored = PairingStore().setKey(robot, *m_pairing))
            setStatus([id = QString::fromStdString(robot)] {
                return tr("Paired with %1: commands to it are signed from now on.").arg(id);
            }, Tone::Good);
        else
            setStatus([error = QString::fromStdString(stored.error().toString())] {
                return tr("Paired for this link, but the pairing could not be stored: %1").arg(error);
            },
                      Tone::Error);
        m_pairing.reset();
    } else if (type == MessageType::Start) {
        m_startPending = false;
        if (m_robotGait && m_robotGait->kind != CpgKind::Sine)
            m_streamer->start();
        setStatus([gait = m_robotGaitName, peer = m_client->peerName()] { return tr("“%1” is running on %2.").arg(gait, peer); },
                  Tone::Good);
    } else if (type == MessageType::Stop) {
        setStatus([peer = m_client->peerName()] { return tr("%1 stopped.").arg(peer); });
    }
    updateControls();
}

void HardwarePanel::onNacked(MessageType type, NackReason reason, const QString &message)
{
    if (type == MessageType::ResetRequest && m_trialBox->isRunning())
        return; // the trial asked; it says what it does about it
    if (type == MessageType::AuthCheck)
        m_pairing.reset();
    if (type == MessageType::Start) {
        m_startPending = false;
        m_streamer->stop();
    }
    if (type == MessageType::AuthCheck && reason == NackReason::BadSignature) {
        setStatus(wrongCode(), Tone::Error);
    } else if (reason == NackReason::SignatureRequired) {
        setStatus(pairFirst(), Tone::Error);
    } else {
        const QString why = message.isEmpty() ? QLatin1String(nackReasonName(reason)) : message;
        setStatus([peer = m_client->peerName(), what = QLatin1String(messageTypeName(type)), why] {
            return tr("%1 refused %2: %3").arg(peer, what, why);
        }, Tone::Error);
    }
    updateControls();
}

void HardwarePanel::onTelemetry(const Telemetry &telemetry)
{
    const bool changed = telemetry.state != m_telemetry.state || telemetry.stopReason != m_telemetry.stopReason;
    m_telemetry = telemetry;
    m_streamer->noteTelemetry(telemetry);
    // The robot ended the motion itself (watchdog, its own stop): stop streaming.
    if (telemetry.state != std::uint8_t(RobotState::Streaming) && m_streamer->isStreaming() && !m_startPending)
        m_streamer->stop();
    m_plot->addTelemetry(telemetry);
    std::map<int, QString> faults;
    for (const ModuleTelemetry &m : telemetry.modules) {
        switch (static_cast<ModuleFault>(m.fault)) {
        case ModuleFault::None: break;
        case ModuleFault::Tracking: faults[m.moduleId] = tr("tracking"); break;
        case ModuleFault::Disabled: faults[m.moduleId] = tr("disabled"); break;
        case ModuleFault::Clamped: faults[m.moduleId] = tr("clamped"); break;
        // The robot's own diagnosis (docs/protocol.md, "Diagnosis").
        case ModuleFault::Stuck: faults[m.moduleId] = tr("stuck"); break;
        case ModuleFault::Limp: faults[m.moduleId] = tr("limp"); break;
        case ModuleFault::Weak: faults[m.moduleId] = tr("weak"); break;
        }
    }
    setFaults(std::move(faults));
    updateRobotState();
    if (changed)
        updateControls();
}

void HardwarePanel::setFaults(std::map<int, QString> faults)
{
    if (faults == m_faults)
        return;
    m_faults = std::move(faults);
    Q_EMIT robotFaultsChanged(m_faults);
}

void HardwarePanel::updateRobotState()
{
    m_robotBox->setTelemetry(m_linkUp ? &m_telemetry : nullptr);
}

void HardwarePanel::updateControls()
{
    m_connect->setText(m_wanted ? tr("Disconnect") : tr("Connect"));
    m_connect->setToolTip(m_wanted ? tr("Close the link to the robot (a running gait is stopped first)")
                                   : tr("Open the link to the robot at this URL"));
    m_url->setEnabled(!m_wanted);
    const bool pairable = m_client && m_linkUp && m_client->hello().signaturesRequired;
    m_pair->setEnabled(pairable);
    m_pair->setToolTip(pairable ? (m_client->isSigning() ? tr("Pair again, with a new code (the robot's key changed)")
                                                        : tr("Enter the pairing code the robot printed, so this studio "
                                                             "may move it"))
                                : tr("Connect to a robot that requires pairing first"));

    const auto scene = m_document->playedScene();
    const bool hasGait = scene.has_value();
    const NamedGait *chosen = hasGait ? &scene->chosen() : nullptr;
    const Gait *gait = hasGait ? &chosen->gait : nullptr;
    QString gaitText = hasGait ? tr("Current gait: %1 (%2)")
                                     .arg(chosen->name, QString::fromStdString(std::string(cpgKindName(gait->kind))))
                               : tr("Current gait: none");
    if (m_robotGait)
        gaitText += QLatin1Char('\n') + tr("On the robot: %1").arg(m_robotGaitName);
    m_gaitLabel->setText(gaitText);
    m_record->setGait(m_robotGait, m_robotGaitName);
    m_trialBox->setRobotGait(m_robotGait, m_robotGaitName, m_document->organism());

    const bool robotMoving = moving(m_telemetry.state);
    const QString pairWhy = tr("This robot takes commands only from paired studios: choose Pair… first.");
    QString pushWhy;
    if (!m_linkUp)
        pushWhy = tr("Connect to a robot first.");
    else if (!mayCommand())
        pushWhy = pairWhy;
    else if (!m_matches)
        pushWhy = tr("The robot is not the document's organism: %1").arg(m_robotBox->checkText());
    else if (!hasGait)
        pushWhy = tr("The robot is not valid, so there is no gait to push.");
    else if (m_uploading)
        pushWhy = tr("A push is in progress.");
    else if (robotMoving)
        pushWhy = tr("The robot is moving; stop it first.");
    m_push->setEnabled(pushWhy.isEmpty());
    if (!pushWhy.isEmpty())
        m_push->setToolTip(pushWhy);
    else if (gait && m_hello && gait->organismHash != m_hello->organismHash)
        m_push->setToolTip(tr("Upload the current gait. It was made for %1, not for this robot: the robot will "
                              "refuse it.")
                               .arg(QString::fromStdString(gait->organismName)));
    else if (isAdapting())
        m_push->setToolTip(tr("Upload the document's gait library; the robot verifies it and switches by its diagnosis"));
    else
        m_push->setToolTip(tr("Upload the current gait; the robot verifies it (SHA-256) before it accepts it"));

    QString startWhy;
    if (!m_linkUp)
        startWhy = tr("Connect to a robot first.");
    else if (!mayCommand())
        startWhy = pairWhy;
    else if (!m_robotGait)
        startWhy = tr("Push a gait first.");
    else if (m_uploading)
        startWhy = tr("A push is in progress.");
    else if (m_startPending || robotMoving)
        startWhy = tr("The gait is already running.");
    else if (m_telemetry.state == std::uint8_t(RobotState::EStopped))
        startWhy = tr("Emergency stop active: press Stop to clear it.");
    m_start->setEnabled(startWhy.isEmpty());
    m_start->setToolTip(startWhy.isEmpty()
                            ? (m_robotGait->kind == CpgKind::Sine
                                   ? tr("Run the pushed gait on the modules' own oscillators")
                                   : tr("Run the pushed gait: its coupled CPG is integrated here and streamed"))
                            : startWhy);
    m_stop->setEnabled(mayCommand());
    m_stop->setToolTip(m_linkUp && !mayCommand()
                           ? pairWhy + QLatin1Char(' ') + tr("The emergency stop works meanwhile.")
                           : tr("Stop the gait: the modules return to 0; also clears an emergency stop"));
    QString trialWhy;
    if (m_linkUp && !mayCommand())
        trialWhy = pairWhy;
    else if (m_linkUp && !m_matches)
        trialWhy = tr("The robot is not the document's organism: %1").arg(m_robotBox->checkText());
    else if (m_uploading)
        trialWhy = tr("A push is in progress.");
    else if (!m_trialBox->isRunning() && (m_startPending || robotMoving))
        trialWhy = tr("The robot is moving; stop it first.");
    m_trialBox->setBlocked(!trialWhy.isEmpty(), trialWhy);
    // Never grey while a robot is connected or being reconnected to.
    m_estopAction->setEnabled(m_linkUp || (m_client && m_wanted));
}

void HardwarePanel::retranslate()
{
    m_linkBox->setTitle(tr("Link"));
    m_urlLabel->setText(tr("&URL:"));
    m_pair->setText(tr("P&air…"));
    m_url->setToolTip(tr("tcp://HOST:PORT or serial:DEVICE?baud=115200"));
    m_gaitBox->setTitle(tr("Gait"));
    m_push->setText(tr("&Push"));
    m_progress->setToolTip(tr("Upload progress"));
    m_start->setText(tr("&Start"));
    m_stop->setText(tr("S&top"));
    m_estopAction->setText(tr("EMERGENCY STOP"));
    m_estopAction->setToolTip(tr("Freeze every module where it is now (Esc)"));
    retranslateAdaptation();
    checkOrganism();
    updateRobotState();
}

void HardwarePanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
