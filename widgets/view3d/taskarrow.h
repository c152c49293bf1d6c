// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"

#include <QLineF>
#include <QSizeF>

#include <functional>
#include <optional>

class QPainter;

namespace loco {

struct Camera;
struct WorldSnapshot;

// Paints the task's direction as an arrow lying on the ground beside the
// robot, on the side facing the eye: along +x (forward), along -x
// (backward), or bent around the robot (rotate-left counter-clockwise,
// rotate-right clockwise seen from above). `toWidget` maps image pixels (as
// Camera::project gives them for an image of `imageSize`) to the painter's
// coordinates. Returns the head, from its base to the tip, for placing a
// label; nullopt when nothing was drawn (no boxes, or behind the eye).
std::optional<QLineF> paintTaskArrow(QPainter &painter, Task task, const WorldSnapshot &snapshot,
                                      const Camera &camera, QSizeF imageSize,
                                      const std::function<QPointF(double, double)> &toWidget);

} // namespace loco
