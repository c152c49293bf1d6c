// SPDX-License-Identifier: GPL-3.0-or-later
#include "hardwarestatusline.h"

#include <QEvent>

namespace loco {

HardwareStatusLine::HardwareStatusLine(QWidget *parent) : QLabel(parent)
{
    setWordWrap(true);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setTextFormat(Qt::PlainText); // peers' and robots' words are shown as they are
}

void HardwareStatusLine::say(Message message, Tone tone)
{
    m_message = std::move(message);
    m_tone = tone;
    static const char *const colours[] = {"", "color: #1b5e20;", "color: #8a5a00;", "color: #b71c1c;"};
    setStyleSheet(QLatin1String(colours[static_cast<int>(tone)]));
    render();
    Q_EMIT said(text());
}

void HardwareStatusLine::render()
{
    setText(m_message ? m_message() : QString());
}

void HardwareStatusLine::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        render();
    QLabel::changeEvent(event);
}

} // namespace loco
