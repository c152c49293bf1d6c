// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "optim/gaitlibrarybuilder.h"

#include <QDialog>

#include <functional>
#include <memory>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace loco {

class GaitLibraryJob;
class StudioDocument;

// Failures dock ▸ Build gait library…: the library's settings (single
// failures or pairs too, the failure modes, true evaluations per scenario,
// seed; physics, task and CPG are the document's), a background build with
// a row of progress per scenario, and its result stored in the document as
// an undo step. A cancelled build keeps what it finished in the document,
// and the next build with the same settings resumes from it. Closing the
// dialog or the studio cancels the build and waits for it.
class GaitLibraryDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(GaitLibraryDialog)

public:
    explicit GaitLibraryDialog(StudioDocument *document, QWidget *parent = nullptr);
    ~GaitLibraryDialog() override;

    // The settings as the form says them (physics etc. from the document);
    // false with `error` set when the modes do not parse.
    bool settings(LibrarySettings &settings, QString *error = nullptr) const;
    void setPairs(bool pairs);
    void setModes(const QString &modes); // "stuck=0,limp"
    void setEvaluationsPerScenario(int evaluations);
    void setSeed(int seed);
    void setEvaluationThreads(int threads); // 0: all cores

    bool isBuilding() const;
    QTableWidget *progressTable() const { return m_table; }
    QPushButton *buildButton() const { return m_build; }
    QString statusText() const;

public Q_SLOTS:
    // Starts (or resumes) the build; false if it cannot start (the status says why).
    bool build();
    void cancel();

Q_SIGNALS:
    void buildFinished(); // the document holds the new library
    void buildStopped();  // cancelled (the partial library kept) or failed

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;

private:
    void showProgress(const LibraryProgress &progress);
    void fillRows(const std::vector<FailureScenario> &scenarios, const GaitLibrary *resumed);
    void jobEnded();
    void abandon();
    void updateButtons();
    void showStatus(std::function<QString()> describe);
    void retranslate();

    StudioDocument *m_document;
    QLabel *m_failuresLabel = nullptr;
    QComboBox *m_failures = nullptr;
    QLabel *m_modesLabel = nullptr;
    QLineEdit *m_modes = nullptr;
    QLabel *m_evaluationsLabel = nullptr;
    QSpinBox *m_evaluations = nullptr;
    QLabel *m_seedLabel = nullptr;
    QSpinBox *m_seed = nullptr;
    QTableWidget *m_table = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    std::function<QString()> m_describeStatus;
    QPushButton *m_build = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    int m_threads = 0;
    std::unique_ptr<GaitLibraryJob> m_job;
};

} // namespace loco
