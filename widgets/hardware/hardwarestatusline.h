// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLabel>

#include <functional>

namespace loco {

// The Hardware panel's status line: one message at a time in a tone
// (colour), word-wrapped so a long message is never cut. It keeps how to
// say the message, not the words, so a language switch retranslates the
// message on show ("Not connected." becomes "Nepřipojeno.").
class HardwareStatusLine final : public QLabel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(HardwareStatusLine)

public:
    enum class Tone { Normal, Good, Warning, Error };
    // Says the message in the current language (tr() inside), with the
    // facts it names captured by value.
    using Message = std::function<QString()>;

    explicit HardwareStatusLine(QWidget *parent = nullptr);

    void say(Message message, Tone tone = Tone::Normal);
    Tone tone() const { return m_tone; }

Q_SIGNALS:
    // A new message (not the same one said again in another language).
    void said(const QString &text);

protected:
    void changeEvent(QEvent *event) override;

private:
    void render();

    Message m_message;
    Tone m_tone = Tone::Normal;
};

} // namespace loco
