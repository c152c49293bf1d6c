// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QComboBox;
class QToolButton;

namespace loco {

class SimView;

// The live view's controls: play/pause, step, restart, speed, follow and
// reset camera. The buttons show the view's own actions (so shortcuts,
// checked state and tooltips have one home); the bar only adds the speed
// selector and keeps it in sync with the view.
class PlaybackBar final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PlaybackBar)

public:
    explicit PlaybackBar(SimView *view, QWidget *parent = nullptr);

    QComboBox *speedBox() const { return m_speed; }

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslateUi();
    void showSpeed(double speed);

    SimView *m_view = nullptr;
    QComboBox *m_speed = nullptr;
};

} // namespace loco
