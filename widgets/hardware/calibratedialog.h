// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibration/calibrationfit.h"
#include "hardware/calibrationstreamer.h"
#include "jobs/jobthread.h"

#include <QDialog>

#include <memory>

class QCheckBox;
class QDialogButtonBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace loco {

class PoseSource;
class RobotClient;
class StudioDocument;

// Hardware ▸ Calibrate… (docs/calibration.md, "Studio"): streams the
// calibration probes to the connected robot, fits the document's physics
// to what it recorded in a background thread, and applies the result to
// the document as one undo step. Cancellable at any point; closing the
// dialog cancels and waits for the fit. With a tracker (the Hardware dock's
// pose source) the whole-body probes' displacement is recorded too, so the
// fit also determines friction.
class CalibrateDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CalibrateDialog)

public:
    // `poseUrl`: the tracker to record poses from; empty for none.
    CalibrateDialog(StudioDocument *document, RobotClient *client, const QString &poseUrl = {},
                    QWidget *parent = nullptr);
    ~CalibrateDialog() override;

    QPushButton *startButton() const { return m_start; }
    QProgressBar *progressBar() const { return m_progress; }
    QLabel *statusLabel() const { return m_status; }
    QCheckBox *usePosesBox() const { return m_usePoses; }

public Q_SLOTS:
    void startCalibration();
    void reject() override;

private:
    void onRecorded(const CalibrationRecording &recording);
    void onFitted(const CalibrationFit &fit, const CalibrationRecording &recording);
    void onFailed(const QString &message);

    StudioDocument *m_document;
    RobotClient *m_client;
    QString m_poseUrl;
    std::unique_ptr<PoseSource> m_poseSource;
    CalibrationStreamer m_streamer;
    QLabel *m_status = nullptr;
    QProgressBar *m_progress = nullptr;
    QCheckBox *m_usePoses = nullptr;
    QPushButton *m_start = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    bool m_running = false;
    JobThread m_worker; // last: joined before the members its work reports to
};

} // namespace loco
