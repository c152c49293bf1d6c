// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QScrollArea>

namespace loco {

// Holds a dock's form: as wide as the form needs, scrolling vertically when
// the screen is shorter than the form (a laptop), so the window never grows
// past the screen's bottom edge. The wheel scrolls it even over the form's
// spin boxes and combo boxes until one is clicked (WheelGuard). When the
// form's size changes (a retranslation makes it wider), its dock hears of it.
class VerticalScrollArea : public QScrollArea
{
public:
    explicit VerticalScrollArea(QWidget *content, QWidget *parent = nullptr);

    QSize minimumSizeHint() const override;
    QSize sizeHint() const override;

protected:
    bool event(QEvent *event) override;

private:
    int scrollBarWidth() const;
};

} // namespace loco
