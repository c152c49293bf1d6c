// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"
#include "organism/organism.h"

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace loco {

// The eight symmetries of the square grid, acting on cells and on each
// module's head direction (a pitch module stays pitch, a yaw module yaw).
// Rotations are counter-clockwise seen from above; MirrorX maps x to -x
// (east <-> west), MirrorY maps y to -y (north <-> south), MirrorDiagonal
// swaps east <-> north and west <-> south, MirrorAntiDiagonal east <-> south.
enum class SquareSymmetry { Identity, Rotate90, Rotate180, Rotate270, MirrorX, MirrorY, MirrorDiagonal, MirrorAntiDiagonal };

// What counts as "the same robot" for a task (docs/shapes.md):
// - AlongAxis (forward, backward): the symmetries that keep the x axis a
//   line, {identity, rotate 180, mirror x, mirror y}. A mirror image, or the
//   robot turned around, walks the same line with a mirrored gait; a quarter
//   turn puts another side forward, so a snake along x and along y are two
//   candidates.
// - Turning (rotate-left, rotate-right): the four rotations; a mirror would
//   turn the other way.
enum class ShapeSymmetry { AlongAxis, Turning };

ShapeSymmetry symmetryFor(Task task);
std::span<const SquareSymmetry> symmetriesOf(ShapeSymmetry symmetry);
// All eight, for footprints.
std::span<const SquareSymmetry> allSquareSymmetries();

Direction transformed(Direction d, SquareSymmetry s);
Orientation transformed(Orientation o, SquareSymmetry s);
// A grid cell (row, column) under the symmetry, about the cell 0, 0; rows
// grow to -y, so a quarter turn maps (row, col) to (-col, row).
std::pair<int, int> transformedCell(std::pair<int, int> cell, SquareSymmetry s);
// The organism with every cell and head direction transformed, renumbered
// in reading order and shifted to row 0, column 0 (Organism's constructor);
// name and description kept.
Organism transformed(const Organism &organism, SquareSymmetry s);

// The canonical key of a robot: the least canonicalGrid() over the
// symmetries of `symmetry`. Two organisms have the same key exactly when one
// is a symmetry of the other.
std::string shapeKey(const Organism &organism, ShapeSymmetry symmetry);
// The organism in the placement whose grid is the key.
Organism canonicalShape(const Organism &organism, ShapeSymmetry symmetry);
// Cells only (orientations ignored) under all eight symmetries: free
// polyomino classes. One line per row, '#' for a cell, '.' for none, no
// trailing '.' (as canonicalGrid()).
std::string footprintKey(const Organism &organism);
// The same for (row, col) cells, in any order and position.
std::string footprintKey(const std::vector<std::pair<int, int>> &cells);
// The cells as they lie, shifted to row 0, column 0, in the key's notation.
std::string footprintText(const std::vector<std::pair<int, int>> &cells);

} // namespace loco
