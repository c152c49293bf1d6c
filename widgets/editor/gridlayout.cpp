// SPDX-License-Identifier: GPL-3.0-or-later
#include "gridlayout.h"

#include <algorithm>
#include <cmath>

namespace loco {

namespace {
constexpr int kMargin = 1;         // empty cells around the organism to grow into
constexpr int kMinFrameRows = 5;   // an empty or tiny robot still gets room
constexpr int kMinFrameCols = 7;
constexpr double kMinFitCell = 14; // cell size range when fitting the area
constexpr double kMaxFitCell = 72;
constexpr double kMinCell = 6;     // and after zooming
constexpr double kMaxCell = 220;
} // namespace

GridFrame GridFrame::united(const GridFrame &other) const
{
    if (isEmpty())
        return other;
    if (other.isEmpty())
        return *this;
    const int t = std::min(top, other.top), l = std::min(left, other.left);
    const int b = std::max(top + rows, other.top + other.rows), r = std::max(left + cols, other.left + other.cols);
    return {t, l, b - t, r - l};
}

GridFrame boundsOf(const GridCells &cells)
{
    GridFrame bounds;
    for (const auto &[c, o] : cells)
        bounds = bounds.united({c.row, c.col, 1, 1});
    return bounds;
}

GridCell moveToOrigin(GridCells &cells)
{
    const GridFrame bounds = boundsOf(cells);
    if (bounds.isEmpty() || (bounds.top == 0 && bounds.left == 0))
        return {0, 0};
    GridCells shifted;
    for (const auto &[c, o] : cells)
        shifted[{c.row - bounds.top, c.col - bounds.left}] = o;
    cells = std::move(shifted);
    return {-bounds.top, -bounds.left};
}

GridFrame editingFrame(const GridCells &cells, const std::vector<GridCell> &extra)
{
    GridFrame f = boundsOf(cells);
    for (GridCell c : extra)
        f = f.united({c.row, c.col, 1, 1});
    if (f.isEmpty()) // nothing yet: cell (0, 0), where the first module goes, in the middle
        return {-(kMinFrameRows / 2), -(kMinFrameCols / 2), kMinFrameRows, kMinFrameCols};
    f = {f.top - kMargin, f.left - kMargin, f.rows + 2 * kMargin, f.cols + 2 * kMargin};
    if (f.rows < kMinFrameRows) {
        f.top -= (kMinFrameRows - f.rows) / 2;
        f.rows = kMinFrameRows;
    }
    if (f.cols < kMinFrameCols) {
        f.left -= (kMinFrameCols - f.cols) / 2;
        f.cols = kMinFrameCols;
    }
    return f;
}

GridLayout GridLayout::fit(const GridFrame &frame, const QRectF &area, double zoom, QPointF scroll)
{
    GridLayout layout;
    layout.m_frame = frame;
    const double across = area.width() / std::max(frame.cols, 1), down = area.height() / std::max(frame.rows, 1);
    const double fit = std::clamp(std::min(across, down), kMinFitCell, kMaxFitCell);
    // Whole pixels keep the grid lines crisp.
    layout.m_cell = std::floor(std::clamp(fit * zoom, kMinCell, kMaxCell));
    const double w = frame.cols * layout.m_cell, h = frame.rows * layout.m_cell;
    const double x = w <= area.width() ? area.x() + std::floor((area.width() - w) / 2)
                                       : area.x() - std::clamp(scroll.x(), 0.0, w - area.width());
    const double y = h <= area.height() ? area.y() + std::floor((area.height() - h) / 2)
                                        : area.y() - std::clamp(scroll.y(), 0.0, h - area.height());
    layout.m_origin = {x - frame.left * layout.m_cell, y - frame.top * layout.m_cell};
    return layout;
}

QRectF GridLayout::cellRect(GridCell c) const
{
    return {m_origin.x() + c.col * m_cell, m_origin.y() + c.row * m_cell, m_cell, m_cell};
}

QRectF GridLayout::frameRect() const
{
    return {cellRect({m_frame.top, m_frame.left}).topLeft(), QSizeF(m_frame.cols * m_cell, m_frame.rows * m_cell)};
}

std::optional<GridCell> GridLayout::cellAt(QPointF pos) const
{
    if (m_cell <= 0)
        return std::nullopt;
    const GridCell c{static_cast<int>(std::floor((pos.y() - m_origin.y()) / m_cell)),
                     static_cast<int>(std::floor((pos.x() - m_origin.x()) / m_cell))};
    return m_frame.contains(c) ? std::optional(c) : std::nullopt;
}

void GridLayout::shift(GridCell shift)
{
    m_frame.top += shift.row;
    m_frame.left += shift.col;
    m_origin -= QPointF(shift.col, shift.row) * m_cell;
}

} // namespace loco
