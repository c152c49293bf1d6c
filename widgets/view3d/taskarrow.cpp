// SPDX-License-Identifier: GPL-3.0-or-later
#include "taskarrow.h"

#include "render/boxgeometry.h"
#include "render/camera.h"
#include "sim/worldsnapshot.h"

#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace loco {

namespace {

struct Ground
{
    double x = 0;
    double y = 0;
};

struct Footprint
{
    double minX = std::numeric_limits<double>::infinity();
    double maxX = -std::numeric_limits<double>::infinity();
    double minY = std::numeric_limits<double>::infinity();
    double maxY = -std::numeric_limits<double>::infinity();
    bool empty() const { return !(minX <= maxX && minY <= maxY); }
};

Footprint footprint(const WorldSnapshot &snapshot)
{
    Footprint f;
    for (const BoxSnapshot &box : snapshot.boxes) {
        for (const auto &p : boxCorners(box)) {
            if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
                continue;
            f.minX = std::min(f.minX, p[0]);
            f.maxX = std::max(f.maxX, p[0]);
            f.minY = std::min(f.minY, p[1]);
            f.maxY = std::max(f.maxY, p[1]);
        }
    }
    return f;
}

// The arrow's outline on the ground: a ribbon along `line` ending in a head.
std::vector<Ground> outline(const std::vector<Ground> &line, double halfWidth, double headHalfWidth,
                            double headLength)
{
    const std::size_t n = line.size();
    std::vector<Ground> left, right;
    Ground d{1, 0};
    for (std::size_t i = 0; i < n; ++i) {
        const Ground &a = line[i == 0 ? 0 : i - 1];
        const Ground &b = line[i == 0 ? 1 : i];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (len > 0)
            d = {(b.x - a.x) / len, (b.y - a.y) / len};
        const Ground normal{-d.y, d.x};
        left.push_back({line[i].x + normal.x * halfWidth, line[i].y + normal.y * halfWidth});
        right.push_back({line[i].x - normal.x * halfWidth, line[i].y - normal.y * halfWidth});
    }
    const Ground end = line.back();
    const Ground normal{-d.y, d.x};
    std::vector<Ground> out = left;
    out.push_back({end.x + normal.x * headHalfWidth, end.y + normal.y * headHalfWidth});
    out.push_back({end.x + d.x * headLength, end.y + d.y * headLength});
    out.push_back({end.x - normal.x * headHalfWidth, end.y - normal.y * headHalfWidth});
    out.insert(out.end(), right.rbegin(), right.rend());
    return out;
}

} // namespace

std::optional<QLineF> paintTaskArrow(QPainter &painter, Task task, const WorldSnapshot &snapshot,
                                      const Camera &camera, QSizeF imageSize,
                                      const std::function<QPointF(double, double)> &toWidget)
{
    const Footprint f = footprint(snapshot);
    const int w = static_cast<int>(imageSize.width());
    const int h = static_cast<int>(imageSize.height());
    if (f.empty() || w <= 0 || h <= 0)
        return std::nullopt;
    const double cx = (f.minX + f.maxX) / 2, cy = (f.minY + f.maxY) / 2;
    const double halfX = (f.maxX - f.minX) / 2, halfY = (f.maxY - f.minY) / 2;
    // Sized by the robot so it reads the same for a snake and a quadruped;
    // u is 10 cm for snake5.
    const double u = std::clamp(std::max(halfX, halfY) * 2, 0.2, 2.0) / 5;
    const double gap = 0.6 * u;
    // On the ground between the robot and the eye: never hidden by the
    // robot nor drawn across it, and inside the picture whenever the robot is.
    const auto eye = camera.eye();
    const double nearSide = eye[1] < cy ? -1.0 : 1.0;

    std::vector<Ground> line;
    switch (task) {
    case Task::Forward:
    case Task::Backward: {
        const double y = cy + nearSide * (halfY + gap);
        const double half = std::max(0.8 * halfX, 1.0 * u);
        const double sense = task == Task::Forward ? 1.0 : -1.0;
        line = {{cx - sense * half, y}, {cx + sense * half, y}};
        break;
    }
    case Task::RotateLeft:
    case Task::RotateRight: {
        // The near half of an ellipse around the robot, counter-clockwise
        // seen from above for rotate-left.
        const double a = halfX + gap, b = halfY + gap;
        const double towardsEye = std::atan2((eye[1] - cy) / b, (eye[0] - cx) / a);
        const double sense = task == Task::RotateLeft ? 1.0 : -1.0;
        const double sweep = 0.8 * std::numbers::pi;
        constexpr int segments = 40;
        for (int i = 0; i <= segments; ++i) {
            const double t = towardsEye + sense * sweep * (static_cast<double>(i) / segments - 0.5);
            line.push_back({cx + a * std::cos(t), cy + b * std::sin(t)});
        }
        break;
    }
    }

    const std::vector<Ground> ground = outline(line, 0.15 * u, 0.4 * u, 0.6 * u);
    QPolygonF polygon;
    for (const Ground &g : ground) {
        const auto p = camera.project({g.x, g.y, 0.0}, w, h);
        if (!p)
            return std::nullopt;
        polygon << toWidget((*p)[0], (*p)[1]);
    }
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(10, 45, 110, 210), 1.5));
    painter.setBrush(QColor(30, 110, 220, 150));
    painter.drawPolygon(polygon);
    painter.restore();
    // The head's base corners and tip follow the ribbon's left side (see outline()).
    const auto n = static_cast<int>(line.size());
    const QPointF base = (polygon.at(n) + polygon.at(n + 2)) / 2;
    return QLineF(base, polygon.at(n + 1));
}

} // namespace loco
