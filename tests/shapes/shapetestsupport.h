// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/gridparser.h"
#include "shapes/shapekey.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace loco::test {

inline Organism shapeFromGrid(const std::string &text)
{
    GridParseResult r = parseGrid(text, "test.grid");
    EXPECT_TRUE(r.ok()) << text;
    return r.organism;
}

// One piece through the organism's own docking (Organism::neighbors), not
// the shape code's.
inline bool isConnected(const Organism &organism)
{
    if (organism.isEmpty())
        return false;
    std::set<int> seen{1};
    std::vector<int> stack{1};
    while (!stack.empty()) {
        const int id = stack.back();
        stack.pop_back();
        for (const Neighbor &n : organism.neighbors(id))
            if (seen.insert(n.moduleId).second)
                stack.push_back(n.moduleId);
    }
    return static_cast<int>(seen.size()) == organism.moduleCount();
}

// Independent of core/shapes: each symmetry as the matrix it is in x (east),
// y (north), written out from the definitions in shapekey.h.
struct Matrix2
{
    int a, b, c, d; // (x, y) -> (a x + b y, c x + d y)
    int det() const { return a * d - b * c; }
};

inline Matrix2 matrixOf(SquareSymmetry s)
{
    switch (s) {
    case SquareSymmetry::Identity: return {1, 0, 0, 1};
    case SquareSymmetry::Rotate90: return {0, -1, 1, 0};
    case SquareSymmetry::Rotate180: return {-1, 0, 0, -1};
    case SquareSymmetry::Rotate270: return {0, 1, -1, 0};
    case SquareSymmetry::MirrorX: return {-1, 0, 0, 1};
    case SquareSymmetry::MirrorY: return {1, 0, 0, -1};
    case SquareSymmetry::MirrorDiagonal: return {0, 1, 1, 0};
    case SquareSymmetry::MirrorAntiDiagonal: return {0, -1, -1, 0};
    }
    return {1, 0, 0, 1};
}

// A grid cell (row, col) moved by the matrix: x = col, y = -row.
inline std::pair<int, int> applyToCell(const Matrix2 &m, std::pair<int, int> cell)
{
    const int x = cell.second, y = -cell.first;
    return {-(m.c * x + m.d * y), m.a * x + m.b * y};
}

inline Direction applyToDirection(const Matrix2 &m, Direction d)
{
    const int x = columnStep(d), y = -rowStep(d);
    const int x2 = m.a * x + m.b * y, y2 = m.c * x + m.d * y;
    for (Direction e : kAllDirections)
        if (columnStep(e) == x2 && -rowStep(e) == y2)
            return e;
    ADD_FAILURE() << "not a direction";
    return d;
}

} // namespace loco::test
