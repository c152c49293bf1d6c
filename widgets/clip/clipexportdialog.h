// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "clipexportjob.h"
#include "gait/gait.h"
#include "organism/organism.h"
#include "render/camera.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"

#include <QDialog>
#include <QSize>

#include <memory>

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace loco {

// View ▸ Export Clip…: asks for a file (GIF or MP4, following the
// extension), the seconds of gait, frames per second and size, then runs a
// ClipExportJob with a progress bar. Cancel stops a running export (no file
// is left) and otherwise closes. Everything it needs comes as values, so the
// live view keeps playing untouched while the clip is made.
class ClipExportDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ClipExportDialog)

public:
    // The largest default size: bigger views are scaled down to fit, keeping
    // their aspect (a GIF of a full-screen view is rarely wanted).
    static constexpr QSize kMaxDefaultSize{1280, 720};

    // `camera` is the start view (SimView::camera()); `viewSize` the view's
    // size in pixels, the default clip size.
    ClipExportDialog(Organism organism, Gait gait, FailureScenario failures, SimConfig config, Camera camera,
                     QSize viewSize, QWidget *parent = nullptr);
    ~ClipExportDialog() override;

    // The default clip size for a view of `viewSize`: capped at
    // kMaxDefaultSize with the aspect kept, at least 16 pixels each way.
    static QSize defaultSize(QSize viewSize);

    ClipSettings settings() const;
    void setFileName(const QString &fileName);
    bool isExporting() const;
    // The running or last job; nullptr before the first export.
    ClipExportJob *job() const { return m_job.get(); }

    // For tests: the controls.
    QLineEdit *fileEdit() const { return m_file; }
    QComboBox *formatBox() const { return m_format; }
    QDoubleSpinBox *secondsBox() const { return m_seconds; }
    QSpinBox *fpsBox() const { return m_fps; }
    QSpinBox *widthBox() const { return m_width; }
    QSpinBox *heightBox() const { return m_height; }
    QProgressBar *progressBar() const { return m_progress; }
    QPushButton *exportButton() const { return m_exportButton; }
    QPushButton *cancelButton() const { return m_cancelButton; }
    QLabel *statusLabel() const { return m_status; }

public Q_SLOTS:
    // Starts the export with the current settings (the Export button).
    void startExport();
    // Stops a running export; closes the dialog when none runs.
    void cancelOrClose();
    void reject() override;

Q_SIGNALS:
    // The clip is complete at `fileName` (the dialog then closes).
    void exported(const QString &fileName);

private:
    void browse();
    void fileNameEdited();
    void formatChosen(int index);
    void setExporting(bool exporting);
    void showProgress(int done, int total);
    void onFinished(const QString &fileName, int frames);
    void onCancelled();
    void onFailed(const QString &message);

    Organism m_organism;
    Gait m_gait;
    FailureScenario m_failures;
    SimConfig m_config;
    Camera m_camera;
    std::unique_ptr<ClipExportJob> m_job;

    QLineEdit *m_file = nullptr;
    QComboBox *m_format = nullptr;
    QDoubleSpinBox *m_seconds = nullptr;
    QSpinBox *m_fps = nullptr;
    QSpinBox *m_width = nullptr;
    QSpinBox *m_height = nullptr;
    QCheckBox *m_follow = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    QPushButton *m_exportButton = nullptr;
    QPushButton *m_cancelButton = nullptr;
    bool m_done = false; // a clip was saved: the button closes with Accepted
};

} // namespace loco
