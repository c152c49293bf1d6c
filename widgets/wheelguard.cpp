// SPDX-License-Identifier: GPL-3.0-or-later
#include "wheelguard.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QEvent>
#include <QWidget>

namespace loco {

namespace {

// The fields whose value the wheel turns.
bool turnsWithWheel(const QObject *object)
{
    return qobject_cast<const QAbstractSpinBox *>(object) || qobject_cast<const QComboBox *>(object);
}

} // namespace

WheelGuard::WheelGuard(QWidget *root) : QObject(root)
{
    guard(root);
}

void WheelGuard::guard(QWidget *widget)
{
    // Every widget is watched for children polished later (a table's cell
    // combo boxes, rows a form adds); installing twice is harmless.
    widget->removeEventFilter(this);
    widget->installEventFilter(this);
    if (turnsWithWheel(widget) && widget->focusPolicy() == Qt::WheelFocus)
        widget->setFocusPolicy(Qt::StrongFocus); // the wheel alone must not focus it
    for (QWidget *child : widget->findChildren<QWidget *>(Qt::FindDirectChildrenOnly))
        guard(child);
}

bool WheelGuard::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::ChildPolished:
        // Sent once a child is fully constructed (ChildAdded comes too early
        // to tell a spin box from a plain widget).
        if (auto *child = qobject_cast<QWidget *>(static_cast<QChildEvent *>(event)->child()))
            guard(child);
        break;
    case QEvent::Wheel:
        if (turnsWithWheel(watched) && !static_cast<QWidget *>(watched)->hasFocus()) {
            // Not for this field: ignored, the event goes on to the parents
            // and reaches the scroll area.
            event->ignore();
            return true;
        }
        break;
    default: break;
    }
    return QObject::eventFilter(watched, event);
}

} // namespace loco
