// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLabel>

namespace loco {

// A status message in a fixed number of lines, so that what sits above and
// below it never moves whatever it says (a Stop button that jumped as the
// message under it wrapped took two clicks that landed on nothing). A
// message too long for its lines is cut with "…" on the last one; the
// whole message is always its tooltip, and message() gives it.
class StatusLine final : public QLabel
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(StatusLine)

public:
    explicit StatusLine(int lines, QWidget *parent = nullptr);

    void setMessage(const QString &text, bool error = false); // an error shows in red
    void clearMessage() { setMessage(QString()); }
    QString message() const { return m_message; }
    bool isError() const { return m_error; }
    bool isElided() const { return m_elided; } // the lines do not show the whole message

protected:
    void resizeEvent(QResizeEvent *event) override;
    void changeEvent(QEvent *event) override;

private:
    void reserveHeight();
    void relayout(); // breaks the message into the lines for the current width

    int m_lines;
    QString m_message;
    bool m_error = false;
    bool m_elided = false;
};

} // namespace loco
