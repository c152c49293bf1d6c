// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulepainter.h"

#include "modulepalette.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <climits>

namespace loco {

void paintModule(QPainter &painter, const QRectF &rect, Orientation orientation, int id, bool numbered)
{
    painter.save();
    const QColor fill = id > 0 ? moduleColor(id) : QColor(176, 190, 205);
    const double radius = std::max(1.5, rect.width() * 0.07);
    painter.setPen(QPen(fill.darker(170), std::max(1.0, rect.width() * 0.025)));
    painter.setBrush(fill);
    painter.drawRoundedRect(rect, radius, radius);

    // The head half is the strip of the cell towards the head direction.
    const Direction head = orientation.head;
    const double dx = columnStep(head), dy = rowStep(head);
    const QPointF centre = rect.center();
    const double half = rect.width() / 2;
    QRectF headHalf = rect;
    if (dx > 0) headHalf.setLeft(centre.x());
    if (dx < 0) headHalf.setRight(centre.x());
    if (dy > 0) headHalf.setTop(centre.y());
    if (dy < 0) headHalf.setBottom(centre.y());
    painter.setPen(Qt::NoPen);
    painter.setBrush(fill.darker(118));
    painter.drawRoundedRect(headHalf, radius, radius);

    // Pitch hinges show their horizontal axis as a line through the centre;
    // yaw hinges a ring, since their axis points out of the screen.
    const QColor ink = fill.darker(220);
    painter.setPen(QPen(ink, std::max(1.0, rect.width() * 0.04)));
    painter.setBrush(Qt::NoBrush);
    if (orientation.kind == HingeKind::Pitch) {
        const QPointF along(dy * half * 0.9, dx * half * 0.9);
        painter.drawLine(centre - along, centre + along);
    } else {
        painter.drawEllipse(centre, half * 0.55, half * 0.55);
        painter.drawEllipse(centre, half * 0.08, half * 0.08);
    }
    const QPointF tip = centre + QPointF(dx, dy) * half * 0.85;
    const QPointF side(-dy * half * 0.16, dx * half * 0.16);
    const QPointF back = centre + QPointF(dx, dy) * half * 0.6;
    QPainterPath arrow;
    arrow.moveTo(tip);
    arrow.lineTo(back + side);
    arrow.lineTo(back - side);
    arrow.closeSubpath();
    painter.setPen(Qt::NoPen);
    painter.setBrush(ink);
    painter.drawPath(arrow);

    if (numbered && id > 0)
        paintModuleNumber(painter, rect, orientation, id, fill);
    painter.restore();
}

int moduleNumberPixelSize(double side)
{
    const int size = static_cast<int>(side * 0.45);
    return size >= kMinNumberPixels ? size : 0;
}

void paintModuleNumber(QPainter &painter, const QRectF &rect, Orientation orientation, int id, const QColor &background)
{
    int pixels = moduleNumberPixelSize(std::min(rect.width(), rect.height()));
    if (pixels == 0)
        return;
    const QString text = QString::number(id);
    QFont font = painter.font();
    font.setBold(true);
    font.setPixelSize(pixels);
    // Two digits beside a head pointing sideways: narrower, never under the minimum.
    const double room = (columnStep(orientation.head) != 0 ? 0.5 : 0.9) * rect.width();
    const double wide = QFontMetricsF(font).horizontalAdvance(text);
    if (wide > room) {
        pixels = std::max(kMinNumberPixels, static_cast<int>(pixels * room / wide));
        font.setPixelSize(pixels);
    }
    // The body half's centre: the number stays clear of the head's arrow.
    const double half = rect.width() / 2;
    const QPointF centre = rect.center()
                           - QPointF(columnStep(orientation.head), rowStep(orientation.head)) * half * 0.5;
    const bool light = background.lightnessF() < 0.45;
    const QColor ink = light ? QColor(255, 255, 255) : QColor(20, 20, 20);
    const QColor halo = light ? QColor(0, 0, 0, 170) : QColor(255, 255, 255, 200);
    QPainterPath path;
    path.addText(0, 0, font, text);
    const QRectF box = path.boundingRect();
    path.translate(centre - box.center());
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(halo, std::max(2.0, pixels * 0.16), Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(path);
    painter.setPen(Qt::NoPen);
    painter.setBrush(ink);
    painter.drawPath(path);
    painter.restore();
}

QIcon orientationIcon(std::optional<Orientation> orientation, int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF rect(1.5, 1.5, size - 3, size - 3);
    if (orientation) {
        paintModule(painter, rect, *orientation, 0);
    } else {
        // Eraser: a dashed empty cell crossed out.
        painter.setPen(QPen(QColor(120, 120, 120), 1.5, Qt::DashLine));
        painter.drawRoundedRect(rect, 3, 3);
        painter.setPen(QPen(QColor(200, 40, 40), std::max(2.0, size * 0.1), Qt::SolidLine, Qt::RoundCap));
        const double m = size * 0.28;
        painter.drawLine(QPointF(m, m), QPointF(size - m, size - m));
        painter.drawLine(QPointF(size - m, m), QPointF(m, size - m));
    }
    return QIcon(pixmap);
}

QPixmap cellsThumbnail(const GridCells &cells, int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    if (cells.empty())
        return pixmap;
    int top = INT_MAX, left = INT_MAX, bottom = INT_MIN, right = INT_MIN;
    for (const auto &[cell, orientation] : cells) {
        top = std::min(top, cell.row);
        bottom = std::max(bottom, cell.row);
        left = std::min(left, cell.col);
        right = std::max(right, cell.col);
    }
    const int rows = bottom - top + 1, cols = right - left + 1;
    const double cell = double(size) / std::max(rows, cols);
    const QPointF origin((size - cols * cell) / 2, (size - rows * cell) / 2);
    QPainter painter(&pixmap);
    painter.setRenderHint(QPainter::Antialiasing);
    int id = 0;
    for (const auto &[c, orientation] : cells) { // the map iterates in reading order
        const QRectF rect(origin.x() + (c.col - left) * cell, origin.y() + (c.row - top) * cell, cell, cell);
        paintModule(painter, rect.adjusted(0.5, 0.5, -0.5, -0.5), orientation, ++id);
    }
    return pixmap;
}

} // namespace loco
