// SPDX-License-Identifier: GPL-3.0-or-later
#include "orientationpalette.h"

#include "modulepainter.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

#include <algorithm>

namespace loco {

namespace {
constexpr int kEraser = 8; // button id of the eraser
constexpr int kIconSize = 26;
} // namespace

const std::array<Orientation, 8> &OrientationPalette::orientations()
{
    static const std::array<Orientation, 8> all{{
        {Direction::East, HingeKind::Pitch},
        {Direction::North, HingeKind::Pitch},
        {Direction::West, HingeKind::Pitch},
        {Direction::South, HingeKind::Pitch},
        {Direction::East, HingeKind::Yaw},
        {Direction::North, HingeKind::Yaw},
        {Direction::West, HingeKind::Yaw},
        {Direction::South, HingeKind::Yaw},
    }};
    return all;
}

OrientationPalette::OrientationPalette(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    m_label = new QLabel(this);
    layout->addWidget(m_label);
    for (int i = 0; i < 9; ++i) {
        auto *button = new QToolButton(this);
        button->setCheckable(true);
        button->setAutoRaise(true);
        button->setToolButtonStyle(Qt::ToolButtonTextUnderIcon);
        button->setIconSize(QSize(kIconSize, kIconSize));
        // The editor keeps the keyboard focus so that its shortcuts work.
        button->setFocusPolicy(Qt::NoFocus);
        const auto orientation = i < kEraser ? std::optional<Orientation>(orientations()[static_cast<std::size_t>(i)])
                                             : std::nullopt;
        button->setIcon(orientationIcon(orientation, kIconSize));
        if (i == kEraser)
            layout->addSpacing(8);
        layout->addWidget(button);
        m_group.addButton(button, i);
        m_buttons[static_cast<std::size_t>(i)] = button;
    }
    layout->addStretch(1);
    m_group.setExclusive(true);
    m_buttons[0]->setChecked(true);
    connect(&m_group, &QButtonGroup::idToggled, this, [this](int, bool checked) {
        if (checked)
            Q_EMIT brushChanged();
    });
    retranslate();
}

std::optional<Orientation> OrientationPalette::brush() const
{
    const int id = m_group.checkedId();
    if (id == kEraser)
        return std::nullopt;
    return orientations()[static_cast<std::size_t>(std::max(id, 0))];
}

void OrientationPalette::setBrush(std::optional<Orientation> brush)
{
    int id = kEraser;
    if (brush) {
        for (int i = 0; i < kEraser; ++i)
            if (orientations()[static_cast<std::size_t>(i)] == *brush)
                id = i;
    }
    m_buttons[static_cast<std::size_t>(id)]->setChecked(true); // emits brushChanged when it changes
}

QString OrientationPalette::orientationName(Orientation o)
{
    const char c = orientationChar(o);
    QString head;
    switch (o.head) {
    case Direction::East: head = tr("head east"); break;
    case Direction::North: head = tr("head north"); break;
    case Direction::West: head = tr("head west"); break;
    case Direction::South: head = tr("head south"); break;
    }
    return o.kind == HingeKind::Pitch ? tr("pitch, %1 (%2)").arg(head, QChar::fromLatin1(c))
                                      : tr("yaw, %1 (%2)").arg(head, QChar::fromLatin1(c));
}

QString OrientationPalette::orientationHelp(Orientation o)
{
    const std::string_view axisText = axisName(hingeAxis(o));
    const QString axis = QString::fromLatin1(axisText.data(), static_cast<qsizetype>(axisText.size()));
    if (o.kind == HingeKind::Yaw)
        return tr("The hinge axis is %1 (up): the module bends in the ground plane; a positive angle turns "
                  "the head half counter-clockwise seen from above.")
            .arg(axis);
    const bool alongX = o.head == Direction::East || o.head == Direction::West;
    return tr("The hinge axis is %1: the module bends in the %2 plane; a positive angle lifts the head half.")
        .arg(axis, alongX ? QStringLiteral("x\u2013z") : QStringLiteral("y\u2013z"));
}

void OrientationPalette::retranslate()
{
    m_label->setText(tr("Brush:"));
    setAccessibleName(tr("Module orientation palette"));
    for (int i = 0; i < kEraser; ++i) {
        const Orientation o = orientations()[static_cast<std::size_t>(i)];
        QToolButton *button = m_buttons[static_cast<std::size_t>(i)];
        const QString name = orientationName(o);
        button->setText(QChar::fromLatin1(orientationChar(o)));
        button->setAccessibleName(tr("Brush: %1").arg(name));
        button->setToolTip(tr("<b>%1</b><br>%2<br>The head half carries the docking face the arrow points "
                              "at.<br>Shortcut: <b>%3</b> (R rotates the module under the cursor, "
                              "Shift+R swaps pitch and yaw)")
                               .arg(name.toHtmlEscaped(), orientationHelp(o).toHtmlEscaped())
                               .arg(i + 1));
    }
    QToolButton *eraser = m_buttons[kEraser];
    eraser->setText(tr("Erase"));
    eraser->setAccessibleName(tr("Eraser"));
    eraser->setToolTip(tr("<b>Eraser</b><br>Click or drag to remove modules. A right click erases with any "
                          "brush; Delete removes the module under the cursor.<br>Shortcut: <b>0</b>"));
}

void OrientationPalette::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace loco
