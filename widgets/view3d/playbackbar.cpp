// SPDX-License-Identifier: GPL-3.0-or-later
#include "playbackbar.h"

#include "simview.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLocale>
#include <QToolButton>

#include <cmath>
#include <limits>

namespace loco {

PlaybackBar::PlaybackBar(SimView *view, QWidget *parent) : QWidget(parent), m_view(view)
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    const auto button = [&](QAction *action, Qt::ToolButtonStyle style) {
        auto *b = new QToolButton(this);
        b->setDefaultAction(action);
        b->setToolButtonStyle(style);
        b->setAutoRaise(true);
        layout->addWidget(b);
        // Shortcuts also work while the focus is on the bar.
        addAction(action);
    };
    button(view->playAction(), Qt::ToolButtonIconOnly);
    button(view->stepAction(), Qt::ToolButtonIconOnly);
    button(view->restartAction(), Qt::ToolButtonIconOnly);
    m_speed = new QComboBox(this);
    m_speed->setFocusPolicy(Qt::ClickFocus); // arrows keep stepping the view
    // As narrow as "10×": the longest entry ("As fast as possible") shows in
    // the popup, and the bar leaves room for the docks at 1366 pixels.
    m_speed->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_speed->setMinimumContentsLength(5);
    for (const double speed : SimView::speeds())
        m_speed->addItem(QString(), speed);
    layout->addWidget(m_speed);
    layout->addStretch(1);
    // Reset camera lives in the main toolbar (and on R): the bar stays
    // narrow enough for the docks beside the view at 1366 pixels.
    button(view->followAction(), Qt::ToolButtonTextOnly);
    button(view->measureAction(), Qt::ToolButtonTextOnly);
    button(view->numbersAction(), Qt::ToolButtonTextOnly);
    addAction(view->resetCameraAction());

    connect(m_speed, &QComboBox::activated, this, [this](int index) {
        m_view->setSpeed(m_speed->itemData(index).toDouble());
    });
    connect(view, &SimView::speedChanged, this, &PlaybackBar::showSpeed);
    retranslateUi();
    showSpeed(view->speed());
}

void PlaybackBar::showSpeed(double speed)
{
    // The nearest offered speed (the view accepts any).
    int best = 0;
    double bestError = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m_speed->count(); ++i) {
        const double error = std::fabs(m_speed->itemData(i).toDouble() - speed);
        if (error < bestError) {
            bestError = error;
            best = i;
        }
    }
    m_speed->setCurrentIndex(best);
}

void PlaybackBar::retranslateUi()
{
    const QLocale locale;
    for (int i = 0; i < m_speed->count(); ++i) {
        const double speed = m_speed->itemData(i).toDouble();
        m_speed->setItemText(i, speed == SimView::kAsFastAsPossible ? tr("As fast as possible")
                                                                   : tr("%1×").arg(locale.toString(speed)));
    }
    m_speed->setToolTip(tr("Playback speed: simulated time per real time"));
}

void PlaybackBar::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

} // namespace loco
