// SPDX-License-Identifier: GPL-3.0-or-later
#include "hardwarepanel.h"

#include "hardware/robotclient.h"

#include <QInputDialog>
#include <QLineEdit>

// The Hardware panel's pairing: what it says after a hello about an
// unpaired robot or a missing pairing, Pair…, and what a keyed robot's
// refusals mean in the studio's words (docs/protocol.md, "Pairing"). The
// acknowledged check is stored in onAcked().

namespace loco {

void HardwarePanel::reportPairing()
{
    if (!m_client)
        return;
    if (m_client->robotIsUnpaired())
        setStatus([peer = m_client->peerName()] {
            return tr("Connected to %1, an unpaired robot: it obeys anyone who can reach it. Give it a key "
                      "(loco-robotd --key-file) and pair with it.")
                .arg(peer);
        }, Tone::Warning);
    else if (m_client->pairingMissing())
        setStatus([peer = m_client->peerName()] {
            return tr("Connected to %1, which takes commands only from paired studios: choose Pair… and enter the "
                      "pairing code the robot printed. Its telemetry and the emergency stop work meanwhile.")
                .arg(peer);
        }, Tone::Warning);
}

bool HardwarePanel::mayCommand() const
{
    return m_client && m_linkUp && !m_client->pairingMissing();
}

HardwareStatusLine::Message HardwarePanel::pairFirst() const
{
    return [peer = m_client ? m_client->peerName() : QString()] {
        return tr("%1 takes commands only from paired studios: choose Pair… and enter the pairing code the robot "
                  "printed.")
            .arg(peer);
    };
}

HardwareStatusLine::Message HardwarePanel::wrongCode() const
{
    return [peer = m_client ? m_client->peerName() : QString()] {
        return tr("Wrong code: %1 did not accept this pairing code. Enter the code the robot printed when its key "
                  "was made; nothing was stored.")
            .arg(peer);
    };
}

void HardwarePanel::pairDialog()
{
    if (!m_client || !m_linkUp)
        return;
    bool ok = false;
    const QString code = QInputDialog::getText(this, tr("Pair with %1").arg(QString::fromStdString(m_client->hello().robotId)),
                                               tr("Pairing code (64 hex digits, as the robot printed it):"),
                                               QLineEdit::Normal, QString(), &ok);
    if (ok)
        pairWith(code);
}

void HardwarePanel::pairWith(const QString &code)
{
    if (!m_client || !m_linkUp)
        return;
    const auto key = LinkKey::fromText(code);
    if (!key) {
        setStatus([] {
            return tr("Not a pairing code: it has 64 hex digits, in groups of 4 separated by “-” as the robot prints it.");
        }, Tone::Error);
        return;
    }
    m_pairing = *key;
    m_client->pair(*key);
    setStatus([peer = m_client->peerName()] { return tr("Checking the pairing code with %1…").arg(peer); });
}

} // namespace loco
