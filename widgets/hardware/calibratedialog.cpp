// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibratedialog.h"

#include "calibration/probeset.h"
#include "document/physicscalibration.h"
#include "document/studiodocument.h"
#include "hardware/posesource.h"
#include "hardware/robotclient.h"
#include "qtstring.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace loco {

namespace {
constexpr int kSteps = 1000; // the bar: first half probing, second half fitting
} // namespace

CalibrateDialog::CalibrateDialog(StudioDocument *document, RobotClient *client, const QString &poseUrl,
                                 QWidget *parent)
    : QDialog(parent), m_document(document), m_client(client), m_poseUrl(poseUrl)
{
    setObjectName(QStringLiteral("calibrateDialog"));
    setWindowTitle(tr("Calibrate the simulator"));
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("The robot makes a minute of test motions: each module steps and sweeps, then the "
                                "whole body crawls. The simulator's physics are then fitted to what it measured "
                                "and set in the project (Edit ▸ Undo takes them back). Give it room to move."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_usePoses = new QCheckBox(tr("Measure the crawls with the tracker at %1 (fits the floor's friction too)").arg(poseUrl),
                               this);
    m_usePoses->setObjectName(QStringLiteral("calibrateUsePoses"));
    m_usePoses->setChecked(!poseUrl.isEmpty());
    m_usePoses->setVisible(!poseUrl.isEmpty());
    layout->addWidget(m_usePoses);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, kSteps);
    m_progress->setValue(0);
    layout->addWidget(m_progress);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("calibrationStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_start = m_buttons->addButton(tr("&Start"), QDialogButtonBox::AcceptRole);
    m_start->setObjectName(QStringLiteral("calibrateStartButton"));
    layout->addWidget(m_buttons);
    connect(m_start, &QPushButton::clicked, this, &CalibrateDialog::startCalibration);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &CalibrateDialog::reject);
    connect(&m_streamer, &CalibrationStreamer::progress, this,
            [this](double done, double total) { m_progress->setValue(static_cast<int>(kSteps / 2 * done / total)); });
    connect(&m_streamer, &CalibrationStreamer::finished, this, &CalibrateDialog::onRecorded);
    connect(&m_streamer, &CalibrationStreamer::failed, this, &CalibrateDialog::onFailed);
}

CalibrateDialog::~CalibrateDialog()
{
    m_worker.cancel();
    m_worker.wait();
}

void CalibrateDialog::startCalibration()
{
    if (m_running)
        return;
    if (!m_client || !m_client->isConnected()) {
        m_status->setText(tr("Connect to a robot first (Hardware dock)."));
        return;
    }
    if (!m_document->organism() || m_client->hello().organismHash != m_document->organism()->contentHash()) {
        m_status->setText(tr("The robot is another organism than the project's."));
        return;
    }
    m_streamer.setPoseSource(nullptr);
    m_poseSource.reset();
    if (m_usePoses->isChecked()) {
        auto source = makePoseSource(m_poseUrl);
        if (!source) {
            m_status->setText(tr("The tracker %1: %2").arg(m_poseUrl, qs(source.error().message)));
            return;
        }
        m_poseSource = std::move(*source);
        m_poseSource->open();
        m_streamer.setPoseSource(m_poseSource.get());
    }
    m_running = true;
    m_start->setEnabled(false);
    m_usePoses->setEnabled(false);
    m_status->setText(tr("Probing the robot…"));
    const Organism &organism = *m_document->organism();
    m_streamer.start(m_client, organism,
                     calibrationProbes(organism.moduleCount(), m_document->settings().request.sim.dt),
                     m_client->peerName());
}

void CalibrateDialog::onRecorded(const CalibrationRecording &recording)
{
    m_status->setText(tr("Fitting the physics to %1 recorded probes…").arg(recording.probes.size()));
    if (!m_document->organism()) {
        onFailed(tr("the project has no robot"));
        return;
    }
    const Organism organism = *m_document->organism();
    const SimConfig base = m_document->settings().request.sim;
    m_worker.start([this, organism, base, recording] {
        FitSettings settings;
        const auto fit = fitCalibration(organism, recording, base, settings, [this](const FitProgress &p) {
            const int value = kSteps / 2 + kSteps / 2 * std::min(p.evaluations, p.maxEvaluations) / p.maxEvaluations;
            QMetaObject::invokeMethod(this, [this, value] { m_progress->setValue(value); }, Qt::QueuedConnection);
            return !m_worker.cancelRequested();
        });
        if (fit)
            QMetaObject::invokeMethod(this, [this, f = *fit, recording] { onFitted(f, recording); }, Qt::QueuedConnection);
        else
            QMetaObject::invokeMethod(this, [this, m = QString::fromStdString(fit.error().message)] { onFailed(m); },
                                      Qt::QueuedConnection);
        QMetaObject::invokeMethod(this, [this] { m_worker.done(); }, Qt::QueuedConnection);
    });
}

void CalibrateDialog::onFitted(const CalibrationFit &fit, const CalibrationRecording &recording)
{
    m_running = false;
    m_progress->setValue(kSteps);
    applyCalibration(*m_document, {QString::fromStdString(recording.robotId), QString::fromStdString(recording.date),
                                   fit.after});
    m_status->setText(tr("Calibrated: joint error %1 → %2 rad.")
                          .arg(fit.residualsBefore.jointRms, 0, 'f', 4)
                          .arg(fit.residualsAfter.jointRms, 0, 'f', 4));
    accept();
}

void CalibrateDialog::onFailed(const QString &message)
{
    m_running = false;
    m_start->setEnabled(true);
    m_usePoses->setEnabled(true);
    m_status->setText(tr("Calibration failed: %1").arg(message));
}

void CalibrateDialog::reject()
{
    if (m_running) {
        m_streamer.cancel();
        m_worker.cancel();
    }
    QDialog::reject();
}

} // namespace loco
