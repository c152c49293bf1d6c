// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapekey.h"

#include <algorithm>
#include <array>
#include <climits>

namespace loco {

namespace {

constexpr std::array<SquareSymmetry, 8> kAll{SquareSymmetry::Identity,  SquareSymmetry::Rotate90,
                                             SquareSymmetry::Rotate180, SquareSymmetry::Rotate270,
                                             SquareSymmetry::MirrorX,   SquareSymmetry::MirrorY,
                                             SquareSymmetry::MirrorDiagonal, SquareSymmetry::MirrorAntiDiagonal};
constexpr std::array<SquareSymmetry, 4> kAlongAxis{SquareSymmetry::Identity, SquareSymmetry::Rotate180,
                                                   SquareSymmetry::MirrorX, SquareSymmetry::MirrorY};
constexpr std::array<SquareSymmetry, 4> kTurning{SquareSymmetry::Identity, SquareSymmetry::Rotate90,
                                                 SquareSymmetry::Rotate180, SquareSymmetry::Rotate270};

// Directions in kAllDirections order (E, N, W, S) are a quarter turn apart,
// so rotations add to the index and every mirror is a fixed permutation.
int directionIndex(Direction d)
{
    return static_cast<int>(d);
}

Direction directionAt(int index)
{
    return kAllDirections[static_cast<std::size_t>(((index % 4) + 4) % 4)];
}

// The unit step of a direction in x, y (x east, y north).
std::pair<int, int> directionVector(Direction d)
{
    return {columnStep(d), -rowStep(d)};
}

} // namespace

ShapeSymmetry symmetryFor(Task task)
{
    return task == Task::Forward || task == Task::Backward ? ShapeSymmetry::AlongAxis : ShapeSymmetry::Turning;
}

std::span<const SquareSymmetry> symmetriesOf(ShapeSymmetry symmetry)
{
    if (symmetry == ShapeSymmetry::AlongAxis)
        return kAlongAxis;
    return kTurning;
}

std::span<const SquareSymmetry> allSquareSymmetries()
{
    return kAll;
}

Direction transformed(Direction d, SquareSymmetry s)
{
    const int i = directionIndex(d);
    switch (s) {
    case SquareSymmetry::Identity: return d;
    case SquareSymmetry::Rotate90: return directionAt(i + 1);
    case SquareSymmetry::Rotate180: return directionAt(i + 2);
    case SquareSymmetry::Rotate270: return directionAt(i + 3);
    // A mirror is the reflection i -> 2k - i about the direction index k
    // it keeps: north (k = 1) for MirrorX, east (k = 0) for MirrorY, half
    // way between east and north (k = 1/2) for the diagonal, between east
    // and south (k = -1/2) for the anti-diagonal.
    case SquareSymmetry::MirrorX: return directionAt(2 - i);
    case SquareSymmetry::MirrorY: return directionAt(-i);
    case SquareSymmetry::MirrorDiagonal: return directionAt(1 - i);
    case SquareSymmetry::MirrorAntiDiagonal: return directionAt(-1 - i);
    }
    return d;
}

Orientation transformed(Orientation o, SquareSymmetry s)
{
    // The head direction is a vector; the hinge kind is not touched: a pitch
    // module's axis is head × z, so it turns with the head.
    return {transformed(o.head, s), o.kind};
}

std::pair<int, int> transformedCell(std::pair<int, int> cell, SquareSymmetry s)
{
    // Position x = col, y = -row; its image is x·g(east) + y·g(north).
    const int x = cell.second, y = -cell.first;
    const auto [ex, ey] = directionVector(transformed(Direction::East, s));
    const auto [nx, ny] = directionVector(transformed(Direction::North, s));
    const int x2 = x * ex + y * nx;
    const int y2 = x * ey + y * ny;
    return {-y2, x2};
}

Organism transformed(const Organism &organism, SquareSymmetry s)
{
    std::vector<Module> modules = organism.modules();
    for (Module &m : modules) {
        const auto [row, col] = transformedCell({m.row, m.col}, s);
        m.row = row;
        m.col = col;
        m.orientation = transformed(m.orientation, s);
    }
    return Organism(organism.name(), organism.description(), std::move(modules));
}

std::string shapeKey(const Organism &organism, ShapeSymmetry symmetry)
{
    std::string best;
    bool first = true;
    for (SquareSymmetry s : symmetriesOf(symmetry)) {
        std::string grid = transformed(organism, s).canonicalGrid();
        if (first || grid < best)
            best = std::move(grid);
        first = false;
    }
    return best;
}

Organism canonicalShape(const Organism &organism, ShapeSymmetry symmetry)
{
    Organism best;
    std::string bestGrid;
    bool first = true;
    for (SquareSymmetry s : symmetriesOf(symmetry)) {
        Organism image = transformed(organism, s);
        std::string grid = image.canonicalGrid();
        if (first || grid < bestGrid) {
            bestGrid = std::move(grid);
            best = std::move(image);
        }
        first = false;
    }
    return best;
}

std::string footprintText(const std::vector<std::pair<int, int>> &cells)
{
    int minRow = INT_MAX, minCol = INT_MAX, maxRow = INT_MIN, maxCol = INT_MIN;
    for (const auto &[row, col] : cells) {
        minRow = std::min(minRow, row);
        minCol = std::min(minCol, col);
        maxRow = std::max(maxRow, row);
        maxCol = std::max(maxCol, col);
    }
    if (cells.empty())
        return {};
    std::vector<std::string> lines(static_cast<std::size_t>(maxRow - minRow + 1),
                                   std::string(static_cast<std::size_t>(maxCol - minCol + 1), '.'));
    for (const auto &[row, col] : cells)
        lines[static_cast<std::size_t>(row - minRow)][static_cast<std::size_t>(col - minCol)] = '#';
    std::string text;
    for (std::string &line : lines) {
        line.erase(line.find_last_not_of('.') + 1);
        text += line;
        text += '\n';
    }
    return text;
}

std::string footprintKey(const std::vector<std::pair<int, int>> &cells)
{
    std::string best;
    bool first = true;
    std::vector<std::pair<int, int>> image(cells.size());
    for (SquareSymmetry s : kAll) {
        std::transform(cells.begin(), cells.end(), image.begin(),
                       [s](std::pair<int, int> c) { return transformedCell(c, s); });
        std::string text = footprintText(image);
        if (first || text < best)
            best = std::move(text);
        first = false;
    }
    return best;
}

std::string footprintKey(const Organism &organism)
{
    std::vector<std::pair<int, int>> cells;
    cells.reserve(organism.modules().size());
    for (const Module &m : organism.modules())
        cells.emplace_back(m.row, m.col);
    return footprintKey(cells);
}

} // namespace loco
