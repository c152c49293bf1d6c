// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QProgressBar;
class QPushButton;

namespace loco {

class StatusLine;

// The row of run buttons under the Optimizer dock's form: Start, Pause,
// Resume, Stop; Continue (the last stopped run) and Continue from
// checkpoint…; the progress bar and a status of three lines. Every part
// keeps its place whatever the status or the progress says: buttons are
// only ever enabled or disabled, never shown or hidden, and the status
// reserves its lines (StatusLine), so a button a user aims at during a run
// is still there when the click lands.
class RunControls final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RunControls)

public:
    static constexpr int kStatusLines = 3;

    explicit RunControls(QWidget *parent = nullptr);

    QPushButton *startButton() const { return m_start; }
    QPushButton *pauseButton() const { return m_pause; }
    QPushButton *resumeButton() const { return m_resume; }
    QPushButton *stopButton() const { return m_stop; }
    QPushButton *continueButton() const { return m_continue; }
    QPushButton *continueFromFileButton() const { return m_continueFromFile; }
    QProgressBar *progressBar() const { return m_progress; }
    StatusLine *status() const { return m_status; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();

    QPushButton *m_start = nullptr;
    QPushButton *m_pause = nullptr;
    QPushButton *m_resume = nullptr;
    QPushButton *m_stop = nullptr;
    QPushButton *m_continue = nullptr;
    QPushButton *m_continueFromFile = nullptr;
    QProgressBar *m_progress = nullptr;
    StatusLine *m_status = nullptr;
};

} // namespace loco
