// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "simscene.h"

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <optional>

namespace loco {

// Finds modules on the screen in one rendered frame, with the frame's own
// camera and poses, so what is picked is what the user sees. The frame's
// image is shown stretched over `widgetSize` (the widget's logical size).
class ModulePicker final
{
public:
    ModulePicker(const SimFrame &frame, QSizeF widgetSize) : m_frame(frame), m_size(widgetSize) {}

    // Image pixel (as Camera::project gives it) to widget coordinates.
    QPointF toWidget(double x, double y) const;
    // The module's centre (the mean of its boxes' centres) in widget
    // coordinates; nullopt when it is outside the widget or behind the eye.
    std::optional<QPointF> centre(int moduleId) const;
    // The bounding rectangle of the module's projected boxes in widget
    // coordinates; nullopt when no corner is in front of the eye.
    std::optional<QRectF> outline(int moduleId) const;
    // Of the modules whose projected outline (bounding rectangle, with a few
    // pixels' slack) holds `pos`, the one whose centre is nearest.
    std::optional<int> moduleAt(QPointF pos) const;

private:
    const SimFrame &m_frame;
    QSizeF m_size;
};

} // namespace loco
