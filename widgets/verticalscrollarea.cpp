// SPDX-License-Identifier: GPL-3.0-or-later
#include "verticalscrollarea.h"

#include "wheelguard.h"

#include <QEvent>
#include <QStyle>

#include <algorithm>

namespace loco {

namespace {

constexpr int kMinimumHeight = 120; // a few rows of the form stay visible

} // namespace

VerticalScrollArea::VerticalScrollArea(QWidget *content, QWidget *parent) : QScrollArea(parent)
{
    setWidget(content);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    new WheelGuard(content); // the wheel scrolls the form, it does not turn unfocused fields
}

bool VerticalScrollArea::event(QEvent *event)
{
    // The form's layout changed: QScrollArea only rearranges its scroll
    // bars; the layout around it must learn the new minimum width too, or a
    // wider form (Czech after English) is cut at the dock's right edge.
    if (event->type() == QEvent::LayoutRequest)
        updateGeometry();
    return QScrollArea::event(event);
}

int VerticalScrollArea::scrollBarWidth() const
{
    return style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, this);
}

QSize VerticalScrollArea::minimumSizeHint() const
{
    // Asked again whenever the form's layout changes (a retranslation, say).
    const QSize form = widget() ? widget()->minimumSizeHint() : QSize();
    return {form.width() + scrollBarWidth(), std::min(form.height(), kMinimumHeight)};
}

QSize VerticalScrollArea::sizeHint() const
{
    const QSize form = widget() ? widget()->sizeHint() : QSize();
    return {form.width() + scrollBarWidth(), form.height()};
}

} // namespace loco
