// SPDX-License-Identifier: GPL-3.0-or-later
// HardwarePanel's part for failure adaptation: the "Adapt to failures on the
// robot" toggle, the library push it makes of Push, and the robot's
// gait-switched reports on the plot and in the status line.
#include "hardwarepanel.h"

#include "document/studiodocument.h"
#include "hardware/robotclient.h"
#include "telemetryplot.h"

#include <QCheckBox>
#include <QGroupBox>
#include <QLayout>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>

#include <optional>

namespace loco {

namespace {

QString scenarioText(const std::string &scenario)
{
    return scenario.empty() ? HardwarePanel::tr("the healthy robot") : QString::fromStdString(scenario);
}

} // namespace

void HardwarePanel::setUpAdaptation()
{
    m_adapt = new QCheckBox(m_gaitBox);
    // Under the push row: it changes what Push sends.
    if (auto *layout = qobject_cast<QBoxLayout *>(m_gaitBox->layout()))
        layout->insertWidget(2, m_adapt);
    connect(m_adapt, &QCheckBox::toggled, this, &HardwarePanel::setAdapting);
    connect(m_document, &StudioDocument::libraryChanged, this, &HardwarePanel::updateAdaptation);
    connect(m_document, &StudioDocument::organismChanged, this, &HardwarePanel::updateAdaptation);
    updateAdaptation();
}

bool HardwarePanel::isAdapting() const
{
    return m_adapt->isChecked() && m_document->libraryFits();
}

void HardwarePanel::setAdapting(bool on)
{
    if (m_adapt->isChecked() != on)
        m_adapt->setChecked(on); // comes back here through toggled
    else if (m_client && m_linkUp && mayCommand()) {
        // Off keeps the gait that plays now; on lets the robot switch by
        // its diagnosis (it also holds the library only after a Push).
        m_client->setAdaptation(on);
        m_lastTold = on ? tr("adapt to failures") : tr("do not adapt to failures");
        setStatus([on, library = m_robotLibrary.has_value()] {
            return !on ? tr("The robot no longer switches gaits by its diagnosis; it keeps the gait it plays.")
                   : library ? tr("The robot switches to its library's gait for the failure it diagnoses.")
                             : tr("Push to upload the gait library; the robot then switches by its diagnosis.");
        });
    }
    updateControls();
}

void HardwarePanel::pushLibrary()
{
    const GaitLibrary &library = *m_document->library();
    m_pushingLibrary = library;
    m_uploading = true;
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    const int gaits = static_cast<int>(library.entries.size());
    setStatus([gaits, peer = m_client->peerName()] {
        return tr("Pushing the gait library (%n gait(s)) to %1…", nullptr, gaits).arg(peer);
    });
    m_client->pushLibrary(library);
    m_lastTold = tr("upload the gait library");
    // The robot switches gaits as it diagnoses: one simulation is no comparison.
    m_plot->clearSimulation();
    updateControls();
}

void HardwarePanel::libraryPushed()
{
    m_robotLibrary = std::move(m_pushingLibrary);
    m_pushingLibrary.reset();
    // The robot's committed gait is the healthy entry, else the robust gait.
    const GaitLibrary &library = *m_robotLibrary;
    if (!library.entries.empty() && library.entries.front().scenario.isHealthy())
        m_robotGait = library.entries.front().gait;
    else if (library.robust)
        m_robotGait = library.robust;
    else if (!library.entries.empty())
        m_robotGait = library.entries.front().gait;
    const int gaits = static_cast<int>(library.entries.size());
    m_robotGaitName = tr("gait library (%n gait(s))", nullptr, gaits);
    m_switchText.clear();
    m_client->setAdaptation(true);
    m_lastTold = tr("adapt to failures");
    setStatus([gaits, peer = m_client->peerName()] {
        return tr("Pushed the gait library (%n gait(s)) to %1; it switches by its own diagnosis.", nullptr, gaits)
            .arg(peer);
    }, Tone::Good);
}

void HardwarePanel::onGaitSwitched(const GaitSwitched &event)
{
    ++m_switchCount;
    const QString diagnosed = scenarioText(event.scenario);
    QString mark;
    HardwareStatusLine::Message message;
    switch (event.choice) {
    case SwitchChoice::Entry: {
        QString entry = diagnosed;
        if (m_robotLibrary && event.entryIndex < m_robotLibrary->entries.size())
            entry = scenarioText(m_robotLibrary->entries[event.entryIndex].scenario.toString());
        mark = tr("library %1").arg(entry);
        message = [entry] { return tr("playing library gait for %1").arg(entry); };
        break;
    }
    case SwitchChoice::Robust:
        mark = tr("robust");
        message = [diagnosed] { return tr("robust gait: no library gait for %1").arg(diagnosed); };
        break;
    case SwitchChoice::Kept:
        mark = tr("kept");
        message = [diagnosed] { return tr("kept the current gait: no library or robust gait for %1").arg(diagnosed); };
        break;
    }
    m_switchText = message();
    // Robot time to gait time through the last telemetry frame of the run,
    // so the status line and the plot's mark say the same time.
    std::optional<double> gaitTime;
    if (m_telemetry.robotTimeUs > 0 && moving(m_telemetry.state)) {
        const double dt = (static_cast<double>(event.robotTimeUs) - static_cast<double>(m_telemetry.robotTimeUs)) / 1e6;
        gaitTime = std::max(0.0, static_cast<double>(m_telemetry.gaitTime) + dt);
        m_plot->markSwitch(mark, *gaitTime);
    }
    const double robotTime = static_cast<double>(event.robotTimeUs) / 1e6;
    // The robot's note says why it found no gait; for an entry the mark says it all.
    const QString note = event.choice == SwitchChoice::Entry ? QString() : QString::fromStdString(event.note);
    setStatus([message, gaitTime, robotTime, note] {
        const QString text = gaitTime ? tr("At %1 s of the gait: %2.").arg(QLocale().toString(*gaitTime, 'f', 1), message())
                                      : tr("Robot at %1 s: %2.").arg(QLocale().toString(robotTime, 'f', 1), message());
        return note.isEmpty() ? text : text + QLatin1Char(' ') + note;
    }, event.choice == SwitchChoice::Entry ? Tone::Good : Tone::Warning);
}

void HardwarePanel::updateAdaptation()
{
    if (!m_adapt)
        return;
    const bool fits = m_document->libraryFits();
    m_adapt->setEnabled(fits);
    m_adapt->setToolTip(fits ? tr("Push uploads the document's gait library; the robot switches by itself to the "
                                  "gait of the failure it diagnoses, also when this studio is gone.")
                             : tr("Build a gait library for this robot first (Failures dock ▸ Build gait library…)."));
}

void HardwarePanel::retranslateAdaptation()
{
    m_adapt->setText(tr("Adapt to failures on the robot"));
    updateAdaptation();
}

} // namespace loco
