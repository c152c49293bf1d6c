// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulepicker.h"

#include "render/boxgeometry.h"

#include <QRectF>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace loco {

namespace {
constexpr double kSlack = 4; // px around a module's outline that still hit it
} // namespace

QPointF ModulePicker::toWidget(double x, double y) const
{
    const QImage &image = m_frame.image;
    if (image.isNull())
        return {x, y};
    // While a resize is on its way the old image is stretched over the widget.
    return {x * m_size.width() / image.width(), y * m_size.height() / image.height()};
}

std::optional<QPointF> ModulePicker::centre(int moduleId) const
{
    if (m_frame.image.isNull())
        return std::nullopt;
    std::array<double, 3> sum{};
    int n = 0;
    for (const BoxSnapshot &box : m_frame.snapshot.boxes) {
        if (box.moduleId != moduleId)
            continue;
        for (int i = 0; i < 3; ++i)
            sum[i] += box.position[i];
        ++n;
    }
    if (n == 0)
        return std::nullopt;
    const auto p = m_frame.camera.project({sum[0] / n, sum[1] / n, sum[2] / n}, m_frame.image.width(),
                                          m_frame.image.height());
    if (!p)
        return std::nullopt;
    const QPointF w = toWidget((*p)[0], (*p)[1]);
    if (!QRectF(QPointF(0, 0), m_size).contains(w))
        return std::nullopt;
    return w;
}

namespace {

struct Extent
{
    double minX = std::numeric_limits<double>::infinity(), minY = minX;
    double maxX = -std::numeric_limits<double>::infinity(), maxY = maxX;

    bool isEmpty() const { return minX > maxX; }
    QRectF rect() const { return QRectF(QPointF(minX, minY), QPointF(maxX, maxY)); }
};

// The projected outlines of the frame's modules (of one module if `only` > 0).
std::map<int, Extent> extentsOf(const SimFrame &frame, const ModulePicker &picker, int only)
{
    const int w = frame.image.width(), h = frame.image.height();
    std::map<int, Extent> extents;
    for (const BoxSnapshot &box : frame.snapshot.boxes) {
        if (only > 0 && box.moduleId != only)
            continue;
        Extent &e = extents[box.moduleId];
        for (const auto &corner : boxCorners(box)) {
            const auto p = frame.camera.project(corner, w, h);
            if (!p)
                continue;
            const QPointF q = picker.toWidget((*p)[0], (*p)[1]);
            e.minX = std::min(e.minX, q.x());
            e.maxX = std::max(e.maxX, q.x());
            e.minY = std::min(e.minY, q.y());
            e.maxY = std::max(e.maxY, q.y());
        }
    }
    return extents;
}

} // namespace

std::optional<QRectF> ModulePicker::outline(int moduleId) const
{
    if (m_frame.image.isNull())
        return std::nullopt;
    const auto extents = extentsOf(m_frame, *this, moduleId);
    const auto it = extents.find(moduleId);
    if (it == extents.end() || it->second.isEmpty())
        return std::nullopt;
    return it->second.rect();
}

std::optional<int> ModulePicker::moduleAt(QPointF pos) const
{
    if (m_frame.image.isNull())
        return std::nullopt;
    std::optional<int> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (const auto &[id, e] : extentsOf(m_frame, *this, 0)) {
        if (pos.x() < e.minX - kSlack || pos.x() > e.maxX + kSlack || pos.y() < e.minY - kSlack
            || pos.y() > e.maxY + kSlack)
            continue;
        const auto c = centre(id);
        if (!c)
            continue;
        const double d = std::hypot(c->x() - pos.x(), c->y() - pos.y());
        if (d < bestDistance) {
            bestDistance = d;
            best = id;
        }
    }
    return best;
}

} // namespace loco
