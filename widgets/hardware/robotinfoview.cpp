// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotinfoview.h"

#include <QEvent>
#include <QLabel>
#include <QVBoxLayout>

namespace loco {

namespace {

QString shortHash(const std::string &hash)
{
    return QString::fromStdString(hash.substr(0, 12));
}

bool moving(std::uint8_t state)
{
    return state == std::uint8_t(RobotState::Armed) || state == std::uint8_t(RobotState::Running) ||
           state == std::uint8_t(RobotState::Streaming);
}

} // namespace

RobotInfoView::RobotInfoView(QWidget *parent) : QGroupBox(parent)
{
    m_info = new QLabel(this);
    m_info->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_info->setWordWrap(true); // a long organism name wraps instead of being cut
    m_check = new QLabel(this);
    m_check->setWordWrap(true);
    m_state = new QLabel(this);
    m_state->setWordWrap(true);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_info);
    layout->addWidget(m_check);
    layout->addWidget(m_state);
    refresh();
}

bool RobotInfoView::setRobot(const std::optional<Hello> &hello, const std::optional<Organism> &document)
{
    m_hello = hello;
    m_document = document;
    if (!hello)
        m_telemetry.reset();
    refresh();
    return m_matches;
}

void RobotInfoView::setTelemetry(const Telemetry *telemetry)
{
    if (telemetry)
        m_telemetry = *telemetry;
    else
        m_telemetry.reset();
    refresh();
}

QString RobotInfoView::infoText() const
{
    return m_info->text();
}

QString RobotInfoView::checkText() const
{
    return m_check->text();
}

QString RobotInfoView::stateText() const
{
    return m_state->text();
}

void RobotInfoView::refresh()
{
    setTitle(tr("Robot"));
    m_matches = false;
    if (!m_hello) {
        m_info->setText(tr("No robot connected."));
        m_info->setToolTip(QString());
        m_check->clear();
    } else {
        const Hello &h = *m_hello;
        m_info->setText(tr("Robot: %1\nFirmware: %2\nModules: %3\nOrganism: %4 (%5)")
                            .arg(QString::fromStdString(h.robotId), QString::fromStdString(h.firmware))
                            .arg(h.moduleIds.size())
                            .arg(QString::fromStdString(h.organismName), shortHash(h.organismHash)));
        m_info->setToolTip(tr("Organism hash %1").arg(QString::fromStdString(h.organismHash)));
        if (!m_document) {
            m_check->setText(tr("⚠ The document's robot is not valid; it cannot be compared."));
        } else if (const QString name = m_document->name().empty() ? tr("untitled")
                                                                  : QString::fromStdString(m_document->name());
                   m_document->contentHash() == h.organismHash) {
            m_matches = true;
            m_check->setText(tr("✔ The robot matches the document's organism %1.").arg(name));
        } else {
            m_check->setText(tr("⚠ Another organism: the robot is %1 (%2), the document is %3 (%4). Its gaits "
                                "will not fit this robot.")
                                 .arg(QString::fromStdString(h.organismName), shortHash(h.organismHash), name,
                                      shortHash(m_document->contentHash())));
        }
        m_check->setStyleSheet(m_matches ? QStringLiteral("color: #1b5e20;") : QStringLiteral("color: #b71c1c;"));
    }

    if (!m_hello || !m_telemetry) {
        m_state->clear();
        return;
    }
    const Telemetry &t = *m_telemetry;
    QString text = tr("Robot state: %1").arg(stateName(t.state));
    if (moving(t.state))
        text += tr(", gait time %1 s").arg(double(t.gaitTime), 0, 'f', 1);
    const auto reason = static_cast<StopReason>(t.stopReason);
    if (!moving(t.state) && reason != StopReason::None) {
        QString why;
        switch (reason) {
        case StopReason::Command: why = tr("stop command"); break;
        case StopReason::Watchdog: why = tr("no heartbeat from the studio"); break;
        case StopReason::Emergency: why = tr("emergency stop"); break;
        case StopReason::LinkLost: why = tr("link lost"); break;
        case StopReason::StreamEnded: why = tr("stream ended"); break;
        case StopReason::None: break;
        }
        text += tr(" (last stop: %1)").arg(why);
    }
    if (t.state == std::uint8_t(RobotState::Streaming))
        text += tr(", buffer %1, underruns %2").arg(t.bufferLevel).arg(t.streamUnderruns);
    m_state->setText(text);
}

QString RobotInfoView::stateName(std::uint8_t state) const
{
    switch (static_cast<RobotState>(state)) {
    case RobotState::Idle: return tr("idle");
    case RobotState::Armed: return tr("armed");
    case RobotState::Running: return tr("running");
    case RobotState::Streaming: return tr("streaming");
    case RobotState::Stopping: return tr("stopping");
    case RobotState::EStopped: return tr("emergency-stopped");
    }
    return tr("unknown (%1)").arg(int(state));
}

void RobotInfoView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        refresh();
    QGroupBox::changeEvent(event);
}

} // namespace loco
