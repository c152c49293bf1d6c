// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gridlayout.h"
#include "organism/orientation.h"
#include "sim/failurescenario.h"
#include "document/studiodocument.h"

#include <optional>
#include <set>
#include <vector>

class QPainter;
class QPalette;

namespace loco {

// Everything the editor's grid shows, as plain values to paint from.
struct EditorScene
{
    const GridCells *cells = nullptr;
    const std::set<GridCell> *stray = nullptr;          // drawn as problems
    const std::vector<GridCell> *fileProblems = nullptr; // where a loaded file had errors
    const FailureScenario *failures = nullptr;          // only for a valid organism
    std::optional<GridCell> current;                    // the cell under the cursor
    std::optional<Orientation> brush;                   // nullopt: the eraser
    bool preview = true;                                // show what a click would do
};

// The side of a module's square in a cell of the layout (a cell less its inset).
double moduleSquareSide(const GridLayout &layout);

// Paints the grid: the frame's cells (greyed where a module would break the
// size limit), the modules numbered in reading order, problem marks,
// failure marks, the cursor with a preview of the brush, and the axes.
void paintEditorGrid(QPainter &painter, const QRectF &area, const GridLayout &layout, const EditorScene &scene,
                     const QPalette &palette);

} // namespace loco
