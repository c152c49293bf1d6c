// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>

class QWidget;

namespace loco {

// Keeps the mouse wheel for scrolling in a scrolled form: over a spin box or
// a combo box that does not have the keyboard focus, the wheel scrolls the
// form around it instead of changing the value (three notches over "Seed"
// once turned 1 into 4 unnoticed). A click focuses the field, and then the
// wheel changes it as usual. Such fields take focus by click or Tab only,
// not by the wheel. Guards `root` and every widget later added under it.
class WheelGuard final : public QObject
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(WheelGuard)

public:
    explicit WheelGuard(QWidget *root);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void guard(QWidget *widget);
};

} // namespace loco
