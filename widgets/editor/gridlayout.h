// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "document/studiodocument.h"

#include <QPointF>
#include <QRectF>

#include <optional>
#include <vector>

namespace loco {

// A rectangle of grid cells, in document rows and columns.
struct GridFrame
{
    int top = 0, left = 0, rows = 0, cols = 0;

    bool isEmpty() const { return rows <= 0 || cols <= 0; }
    bool contains(GridCell c) const
    {
        return c.row >= top && c.row < top + rows && c.col >= left && c.col < left + cols;
    }
    GridFrame united(const GridFrame &other) const;
};

// The bounding box of the cells; empty for no cells.
GridFrame boundsOf(const GridCells &cells);

// Shifts the cells so their bounding box starts at row 0, column 0, as in the
// Organism built from them; returns the shift that was added.
GridCell moveToOrigin(GridCells &cells);

// The cells the editor shows: the cells (and `extra` marks) with a margin of
// empty cells to grow into, at least a few cells across even when empty.
GridFrame editingFrame(const GridCells &cells, const std::vector<GridCell> &extra);

// Where a frame of cells is drawn in a widget.
class GridLayout final
{
public:
    GridLayout() = default;
    // Fits the frame into `area` (a cell between a minimum and a maximum
    // size) times `zoom`; centred when smaller than the area, otherwise
    // scrolled by `scroll` pixels (clamped).
    static GridLayout fit(const GridFrame &frame, const QRectF &area, double zoom, QPointF scroll);

    const GridFrame &frame() const { return m_frame; }
    double cell() const { return m_cell; }         // side of a cell in pixels
    QPointF origin() const { return m_origin; }    // top-left pixel of cell (0, 0)
    QRectF cellRect(GridCell c) const;
    QRectF frameRect() const;
    std::optional<GridCell> cellAt(QPointF pos) const; // nullopt outside the frame

    // Keeps every cell on the same pixels after the document's cells moved
    // by `shift` (see moveToOrigin).
    void shift(GridCell shift);
    // Shows more cells around without moving the ones shown.
    void growTo(const GridFrame &frame) { m_frame = m_frame.united(frame); }

private:
    GridFrame m_frame;
    double m_cell = 0;
    QPointF m_origin;
};

} // namespace loco
