// SPDX-License-Identifier: GPL-3.0-or-later
#include "hardwarepanel.h"

#include "robotinfoview.h"
#include "telemetryplot.h"
#include "trialbox.h"

#include "document/studiodocument.h"
#include "hardware/linkurl.h"
#include "hardware/robotclient.h"
#include "hardware/setpointstreamer.h"

#include <QComboBox>
#include <QLocale>
#include <QProgressBar>
#include <QSettings>

// The Hardware panel's link: opening it (one RobotClient per connection),
// closing it, losing and regaining it, and the hello that starts each
// session (docs/protocol.md, "The Hardware panel").

namespace loco {

namespace {

constexpr int kMaxRecentUrls = 8;

} // namespace

void HardwarePanel::rememberUrl(const QString &url)
{
    QStringList recent = m_settings.value(QLatin1String(kRecentUrlsKey)).toStringList();
    recent.removeAll(url);
    recent.prepend(url);
    while (recent.size() > kMaxRecentUrls)
        recent.removeLast();
    m_settings.setValue(QLatin1String(kUrlKey), url);
    m_settings.setValue(QLatin1String(kRecentUrlsKey), recent);
    const QSignalBlocker block(m_url);
    m_url->clear();
    m_url->addItems(recent);
    m_url->setCurrentText(url);
}

void HardwarePanel::connectToRobot()
{
    const QString text = m_url->currentText().trimmed();
    const auto url = LinkUrl::parse(text);
    if (!url) {
        setStatus([error = QString::fromStdString(url.error().toString())] { return tr("Not a robot link: %1").arg(error); },
                  Tone::Error);
        return;
    }
    if (m_wanted) {
        dropClient();
        linkEnded();
    }
    rememberUrl(text);
    // A fresh client per connection: nothing queued for the last robot
    // (an upload, a start) can reach this one.
    m_client = new RobotClient(this);
    RobotClient *c = m_client;
    connect(c, &RobotClient::helloReceived, this, &HardwarePanel::onHello);
    connect(c, &RobotClient::reconnecting, this, [this](const QString &reason, int attempt) {
        if (m_lostAt.isNull() && (moving(m_telemetry.state) || m_startPending || m_streamer->isStreaming())) {
            m_lostAt = QDateTime::currentDateTime();
            m_lostGait = m_robotGaitName;
        }
        m_linkUp = false;
        m_streamer->stop();
        m_startPending = false;
        setStatus(afterLostNote([attempt, reason] { return tr("Reconnecting, attempt %1 (%2)…").arg(attempt).arg(reason); }),
                  Tone::Warning);
        updateControls();
    });
    connect(c, &RobotClient::uploadProgress, this, [this](qint64 done, qint64 total) {
        m_progress->setRange(0, static_cast<int>(std::max<qint64>(1, total)));
        m_progress->setValue(static_cast<int>(done));
    });
    connect(c, &RobotClient::uploadFinished, this, [this](const QString &sha) {
        m_uploading = false;
        if (m_pushingLibrary) {
            m_progress->setValue(m_progress->maximum());
            libraryPushed();
            updateControls();
            return;
        }
        m_robotGait = m_pushing;
        m_robotGaitName = m_pushingName;
        m_robotLibrary.reset(); // a plain gait replaces the robot's library
        m_pushing.reset();
        m_progress->setValue(m_progress->maximum());
        setStatus([gait = m_robotGaitName, peer = m_client->peerName(), sha] {
            return tr("Pushed “%1” to %2; the robot verified it (SHA-256 %3).").arg(gait, peer, sha.left(12));
        }, Tone::Good);
        updateControls();
    });
    connect(c, &RobotClient::uploadFailed, this, [this](const QString &message, bool refused) {
        m_uploading = false;
        m_pushingLibrary.reset();
        m_pushing.reset();
        m_progress->setValue(0);
        if (m_client->pairingMissing())
            setStatus(pairFirst(), Tone::Error); // the robot took a key while we reconnected
        else
            setStatus([refused, message] {
                return refused ? tr("The robot refused the gait: %1").arg(message) : tr("Push failed: %1").arg(message);
            }, Tone::Error);
        updateControls();
    });
    connect(c, &RobotClient::commandAcked, this, &HardwarePanel::onAcked);
    connect(c, &RobotClient::commandNacked, this, &HardwarePanel::onNacked);
    connect(c, &RobotClient::emergencyStopAcked, this, [this] {
        setStatus([peer = m_client->peerName()] { return tr("%1 acknowledged the emergency stop. Stop clears it.").arg(peer); },
                  Tone::Warning);
    });
    connect(c, &RobotClient::telemetryReceived, this, &HardwarePanel::onTelemetry);
    connect(c, &RobotClient::gaitSwitched, this, &HardwarePanel::onGaitSwitched);
    connect(c, &RobotClient::diagnosisReceived, this, &HardwarePanel::diagnosisReceived);
    connect(c, &RobotClient::errorOccurred, this,
            [this](const QString &message) {
                setStatus(afterLostNote([message] { return tr("Error: %1").arg(message); }), Tone::Error);
            });
    connect(c, &RobotClient::disconnected, this, &HardwarePanel::linkEnded);
    m_wanted = true;
    setStatus([peer = url->toString()] { return tr("Connecting to %1…").arg(peer); });
    updateControls();
    c->connectTo(*url);
}

void HardwarePanel::disconnectFromRobot()
{
    if (!m_wanted)
        return;
    const QString peer = m_client ? m_client->peerName() : QString();
    if (mayCommand() && moving(m_telemetry.state))
        m_client->stop(); // best effort; the robot's watchdog stops it anyway
    dropClient();
    linkEnded();
    setStatus([peer] { return tr("Disconnected from %1.").arg(peer); });
}

void HardwarePanel::dropClient()
{
    if (!m_client)
        return;
    RobotClient *c = m_client;
    m_client = nullptr;
    m_trialBox->setClient(nullptr, {});
    disconnect(c, nullptr, this, nullptr);
    c->disconnectFromRobot();
    // Later: we may be inside one of its signals.
    c->deleteLater();
}

// Said first while the link is down after it dropped mid-gait.
HardwareStatusLine::Message HardwarePanel::afterLostNote(HardwareStatusLine::Message message) const
{
    if (m_lostAt.isNull())
        return message;
    return [at = m_lostAt, gait = m_lostGait, told = m_lastTold, message] {
        return tr("The link to the robot was lost at %1 while “%2” was running; the robot was last told: %3. "
                  "Its watchdog stops it when the studio falls silent. ")
                   .arg(QLocale().toString(at.time(), QLocale::LongFormat), gait,
                        told.isEmpty() ? tr("nothing yet") : told) +
               message();
    };
}

void HardwarePanel::linkEnded()
{
    const bool was = m_linkUp || m_wanted;
    m_lostAt = {};
    m_estopPending = false;
    m_wanted = false;
    m_linkUp = false;
    m_hello.reset();
    m_uploading = false;
    m_startPending = false;
    m_pushing.reset();
    m_robotGait.reset();
    m_pushingLibrary.reset();
    m_robotLibrary.reset();
    m_switchText.clear();
    Q_EMIT diagnosisCleared();
    m_trialBox->setClient(nullptr, {});
    m_telemetry = {};
    m_streamer->stop();
    m_progress->setValue(0);
    setFaults({});
    checkOrganism();
    updateRobotState();
    if (was)
        Q_EMIT connectionChanged(false);
}

void HardwarePanel::onHello(const Hello &hello)
{
    const bool first = !m_hello.has_value();
    m_hello = hello;
    m_linkUp = true;
    if (m_estopPending) {
        m_estopPending = false;
        m_client->emergencyStop();
        m_lastTold = tr("emergency stop");
        setStatus([peer = m_client->peerName()] { return tr("The link is back: emergency stop sent to %1.").arg(peer); },
                  Tone::Warning);
    } else if (!m_lostAt.isNull()) {
        setStatus(afterLostNote([] { return tr("The link is back."); }), Tone::Warning);
    }
    m_lostAt = {};
    // Telemetry subscriptions do not survive a new link.
    const bool feedback = m_robotGait && m_robotGait->kind == CpgKind::FbNonlinear;
    m_client->requestTelemetry(feedback ? kFeedbackTelemetryHz : kTelemetryHz);
    // The robot may already hold the document's gait (pushed in an earlier session).
    if (!m_robotGait && !hello.gaitHash.empty()) {
        if (const auto scene = m_document->playedScene();
            scene && gaitSha(gaitBytes(scene->chosen().gait)) == hello.gaitHash) {
            m_robotGait = scene->chosen().gait;
            m_robotGaitName = scene->chosen().name;
        }
    }
    m_plot->setModuleCount(static_cast<int>(hello.moduleIds.size()));
    m_trialBox->setClient(m_client, m_url->currentText().trimmed());
    checkOrganism();
    setStatus([peer = m_client->peerName()] { return tr("Connected to %1.").arg(peer); }, Tone::Good);
    reportPairing();
    if (first)
        Q_EMIT connectionChanged(true);
}

} // namespace loco
