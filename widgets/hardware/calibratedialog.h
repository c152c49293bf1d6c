// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibration/calibrationfit.h"
#include "hardware/calibrationstreamer.h"
#include "jobs/jobthread.h"

#include <QDialog>

class QDialogButtonBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace loco {

class RobotClient;
class StudioDocument;

// Hardware ▸ Calibrate… (docs/calibration.md, "Studio"): streams the
// calibration probes to the connected robot, fits the document's physics
// to what it recorded in a background thread, and applies the result to
// the document as one undo step. Cancellable at any point; closing the
// dialog cancels and waits for the fit.
class CalibrateDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CalibrateDialog)

public:
    CalibrateDialog(StudioDocument *document, RobotClient *client, QWidget *parent = nullptr);
    ~CalibrateDialog() override;

    QPushButton *startButton() const { return m_start; }
    QProgressBar *progressBar() const { return m_progress; }
    QLabel *statusLabel() const { return m_status; }

public Q_SLOTS:
    void startCalibration();
    void reject() override;

private:
    void onRecorded(const CalibrationRecording &recording);
    void onFitted(const CalibrationFit &fit, const CalibrationRecording &recording);
    void onFailed(const QString &message);

    StudioDocument *m_document;
    RobotClient *m_client;
    CalibrationStreamer m_streamer;
    QLabel *m_status = nullptr;
    QProgressBar *m_progress = nullptr;
    QPushButton *m_start = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    bool m_running = false;
    JobThread m_worker; // last: joined before the members its work reports to
};

} // namespace loco
