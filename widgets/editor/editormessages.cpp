// SPDX-License-Identifier: GPL-3.0-or-later
#include "editormessages.h"

#include <QEvent>
#include <QLabel>
#include <QResizeEvent>
#include <QVBoxLayout>

#include <algorithm>
#include <climits>

namespace loco {

namespace {

constexpr int kProblemLines = 3;   // "valid robot" and a gait note, or a few problems
constexpr int kMinStatusLines = 2;

int wrappedHeight(const QFontMetrics &fm, int width, const QString &text)
{
    return fm.boundingRect(QRect(0, 0, std::max(width, 1), INT_MAX), Qt::TextWordWrap, text).height();
}

// The longest start of `text` that, with "…", fits the box when wrapped.
QString cutToFit(const QFontMetrics &fm, int width, int height, const QString &text)
{
    if (wrappedHeight(fm, width, text) <= height)
        return text;
    qsizetype fits = 0, tooLong = text.size();
    while (tooLong - fits > 1) {
        const qsizetype mid = (fits + tooLong) / 2;
        (wrappedHeight(fm, width, text.left(mid) + QChar(0x2026)) <= height ? fits : tooLong) = mid;
    }
    return text.left(fits) + QChar(0x2026);
}

} // namespace

EditorMessages::EditorMessages(QWidget *parent)
    : QWidget(parent), m_problemsLabel(new QLabel(this)), m_statusLabel(new QLabel(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QLabel *label : {m_problemsLabel, m_statusLabel}) {
        label->setTextFormat(Qt::PlainText);
        label->setWordWrap(true);
        label->setAlignment(Qt::AlignLeft | Qt::AlignTop);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
        layout->addWidget(label);
    }
    m_problemsLabel->setObjectName(QStringLiteral("validationMessages"));
    m_statusLabel->setObjectName(QStringLiteral("editorStatus"));
    QPalette muted = m_statusLabel->palette();
    muted.setColor(QPalette::WindowText, palette().color(QPalette::PlaceholderText));
    m_statusLabel->setPalette(muted);
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
    updateHeights();
}

QString EditorMessages::keyHelp() const
{
    return tr("Left click: place \u00b7 right click: erase \u00b7 drag: paint \u00b7 R: rotate \u00b7 Shift+R: "
              "pitch/yaw \u00b7 1–8: brush, 0: eraser \u00b7 Ctrl+click: failure \u00b7 Ctrl+wheel: zoom");
}

void EditorMessages::setProblems(const QStringList &lines, bool problem)
{
    m_problemLines = lines;
    m_problem = problem;
    QPalette pal = m_problemsLabel->palette();
    pal.setColor(QPalette::WindowText, problem ? QColor(190, 30, 30) : palette().color(QPalette::WindowText));
    m_problemsLabel->setPalette(pal);
    showProblems();
}

void EditorMessages::setStatus(const QString &message)
{
    m_status = message;
    showStatus();
}

// Lines that do not fit give way to a count of them; a single line too
// long for the box is cut.
void EditorMessages::showProblems()
{
    const QFontMetrics fm(m_problemsLabel->font());
    const int width = m_problemsLabel->width(), height = m_problemsLabel->height();
    const QString all = m_problemLines.join(QLatin1Char('\n'));
    QString shown = all;
    for (qsizetype kept = m_problemLines.size() - 1; kept >= 1 && wrappedHeight(fm, width, shown) > height; --kept) {
        const auto left = static_cast<int>(m_problemLines.size() - kept);
        shown = QStringList(m_problemLines.mid(0, kept)).join(QLatin1Char('\n')) + QLatin1Char('\n')
                + tr("\u2026 and %n more (in the tooltip)", nullptr, left);
    }
    m_problemsLabel->setText(cutToFit(fm, width, height, shown));
    m_problemsLabel->setToolTip(m_problemsLabel->text() == all ? QString() : all);
}

void EditorMessages::showStatus()
{
    const QString text = m_status.isEmpty() ? keyHelp() : m_status;
    m_statusLabel->setText(cutToFit(QFontMetrics(m_statusLabel->font()), m_statusLabel->width(),
                                    m_statusLabel->height(), text));
    m_statusLabel->setToolTip(m_statusLabel->text() == text ? QString() : text);
}

// The heights depend on the width and the font only, never on the text shown.
void EditorMessages::updateHeights()
{
    const QFontMetrics fm(font());
    const int width = std::max(contentsRect().width(), 1);
    m_problemsLabel->setFixedHeight(kProblemLines * fm.lineSpacing());
    m_statusLabel->setFixedHeight(std::max(kMinStatusLines * fm.lineSpacing(), wrappedHeight(fm, width, keyHelp())));
    // Laid out now, so the texts are fitted to the boxes they will have.
    m_problemsLabel->resize(width, m_problemsLabel->height());
    m_statusLabel->resize(width, m_statusLabel->height());
    showProblems();
    showStatus();
}

void EditorMessages::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    if (event->size().width() != event->oldSize().width())
        updateHeights();
}

void EditorMessages::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::FontChange)
        updateHeights(); // the key help is another text now, or another size
    QWidget::changeEvent(event);
}

} // namespace loco
