// SPDX-License-Identifier: GPL-3.0-or-later
#include "runcontrols.h"

#include "statusline.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

namespace loco {

RunControls::RunControls(QWidget *parent) : QWidget(parent)
{
    const auto button = [this](const char *name) {
        auto *b = new QPushButton(this);
        b->setObjectName(QLatin1String(name));
        return b;
    };
    m_start = button("startButton");
    m_pause = button("pauseButton");
    m_resume = button("resumeButton");
    m_stop = button("stopButton");
    m_continue = button("continueButton");
    m_continueFromFile = button("continueFromFileButton");
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("progressBar"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setTextVisible(true);
    m_status = new StatusLine(kStatusLines, this);
    m_status->setObjectName(QStringLiteral("statusLabel"));

    auto *runButtons = new QHBoxLayout;
    for (QPushButton *b : {m_start, m_pause, m_resume, m_stop})
        runButtons->addWidget(b);
    auto *continueButtons = new QHBoxLayout;
    continueButtons->addWidget(m_continue);
    continueButtons->addWidget(m_continueFromFile);
    continueButtons->addStretch(1);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(runButtons);
    layout->addLayout(continueButtons);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    retranslate();
}

void RunControls::retranslate()
{
    m_start->setText(tr("&Start"));
    m_pause->setText(tr("&Pause"));
    m_pause->setToolTip(tr("Finish the current iteration, then hold; the run stays in memory "
                           "(and in the checkpoint file, if one is set)"));
    m_resume->setText(tr("&Resume"));
    m_resume->setToolTip(tr("Continue the paused run"));
    m_stop->setText(tr("S&top"));
    m_stop->setToolTip(tr("End the run after the current iteration and add its best gait to the project; "
                          "Continue goes on from there"));
    m_continue->setText(tr("Co&ntinue"));
    m_continueFromFile->setText(tr("Continue from checkpoint…"));
}

void RunControls::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
