// SPDX-License-Identifier: GPL-3.0-or-later
#include "statusline.h"

#include <QEvent>
#include <QFontMetrics>
#include <QTextLayout>

#include <algorithm>

namespace loco {

StatusLine::StatusLine(int lines, QWidget *parent) : QLabel(parent), m_lines(std::max(1, lines))
{
    setTextFormat(Qt::PlainText);
    setWordWrap(false); // the lines are broken here, to the width the label has
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setAlignment(Qt::AlignLeft | Qt::AlignTop);
    // Any width the layout gives (a long message never widens the dock), and
    // always the same height.
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    reserveHeight();
}

void StatusLine::reserveHeight()
{
    const QMargins m = contentsMargins();
    setFixedHeight(fontMetrics().lineSpacing() * m_lines + m.top() + m.bottom() + 2 * margin());
}

void StatusLine::setMessage(const QString &text, bool error)
{
    m_message = text;
    if (m_error != error) {
        m_error = error;
        QPalette p = palette();
        p.setColor(QPalette::WindowText, error ? QColor(0xb0, 0x00, 0x20) : QPalette().color(QPalette::WindowText));
        setPalette(p);
    }
    setToolTip(text);
    relayout();
}

void StatusLine::resizeEvent(QResizeEvent *event)
{
    QLabel::resizeEvent(event);
    relayout();
}

void StatusLine::changeEvent(QEvent *event)
{
    QLabel::changeEvent(event);
    if (event->type() == QEvent::FontChange) {
        reserveHeight();
        relayout();
    }
}

void StatusLine::relayout()
{
    const int width = std::max(1, contentsRect().width() - 2 * margin());
    const QStringList paragraphs = m_message.split(QLatin1Char('\n'));
    QStringList lines; // shown as they are
    QString rest;      // the last line's share: everything from its start on
    for (qsizetype p = 0; p < paragraphs.size() && rest.isEmpty(); ++p) {
        const QString &paragraph = paragraphs[p];
        QTextLayout layout(paragraph, font());
        QTextOption option;
        option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
        layout.setTextOption(option);
        layout.beginLayout();
        for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
            line.setLineWidth(width);
            if (lines.size() == m_lines - 1) {
                QStringList tail = paragraphs.mid(p + 1);
                tail.prepend(paragraph.mid(line.textStart()));
                rest = tail.join(QLatin1Char(' '));
                break;
            }
            lines << paragraph.mid(line.textStart(), line.textLength()).trimmed();
        }
        layout.endLayout();
    }
    const QString last = rest.simplified();
    const QString shown = QFontMetrics(font()).elidedText(last, Qt::ElideRight, width);
    m_elided = shown != last;
    if (!last.isEmpty())
        lines << shown;
    setText(lines.join(QLatin1Char('\n')));
}

} // namespace loco
