// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapes/shapekey.h"

#include "shapetestsupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace loco {
namespace {

using test::applyToCell;
using test::applyToDirection;
using test::matrixOf;
using test::shapeFromGrid;

// No symmetry maps it to itself, nor do two symmetries agree on it: every
// one of its eight images is another grid.
const char *const kChiral = ">E.\n.^N\n.v.\n";

std::set<std::string> gridsOf(const Organism &organism, std::span<const SquareSymmetry> symmetries)
{
    std::set<std::string> grids;
    for (SquareSymmetry s : symmetries)
        grids.insert(transformed(organism, s).canonicalGrid());
    return grids;
}

TEST(ShapeKey, CellsAndHeadsMoveAsTheSymmetryNamesThem)
{
    for (SquareSymmetry s : allSquareSymmetries()) {
        const test::Matrix2 m = matrixOf(s);
        for (int row = -3; row <= 3; ++row)
            for (int col = -3; col <= 3; ++col)
                EXPECT_EQ(transformedCell({row, col}, s), applyToCell(m, {row, col})) << static_cast<int>(s);
        for (Direction d : kAllDirections)
            EXPECT_EQ(transformed(d, s), applyToDirection(m, d)) << static_cast<int>(s);
    }
    // The header's words, read literally.
    EXPECT_EQ(transformed(Direction::East, SquareSymmetry::Rotate90), Direction::North);
    EXPECT_EQ(transformed(Direction::East, SquareSymmetry::MirrorX), Direction::West);
    EXPECT_EQ(transformed(Direction::North, SquareSymmetry::MirrorX), Direction::North);
    EXPECT_EQ(transformed(Direction::North, SquareSymmetry::MirrorY), Direction::South);
    EXPECT_EQ(transformed(Direction::East, SquareSymmetry::MirrorDiagonal), Direction::North);
    EXPECT_EQ(transformed(Direction::West, SquareSymmetry::MirrorDiagonal), Direction::South);
    EXPECT_EQ(transformed(Direction::East, SquareSymmetry::MirrorAntiDiagonal), Direction::South);
    // A quarter turn counter-clockwise seen from above takes the first row
    // (furthest in +y) to the first column (furthest in -x).
    EXPECT_EQ(transformed(shapeFromGrid(">>>\n"), SquareSymmetry::Rotate90).canonicalGrid(), "^\n^\n^\n");
    EXPECT_EQ(transformed(shapeFromGrid(">.\n>>\n"), SquareSymmetry::Rotate90).canonicalGrid(), ".^\n^^\n");
}

TEST(ShapeKey, PitchStaysPitchAndItsAxisFollowsTheHead)
{
    // A pitch module's axis is head x z: a rotation turns it with the
    // head, a mirror turns it and reverses it (an axial vector), so
    // "positive lifts the head" still holds in the image.
    for (SquareSymmetry s : allSquareSymmetries()) {
        const test::Matrix2 m = matrixOf(s);
        for (Direction d : kAllDirections) {
            const Orientation pitch{d, HingeKind::Pitch};
            const Orientation image = transformed(pitch, s);
            EXPECT_EQ(image.kind, HingeKind::Pitch);
            const Axis a = hingeAxis(pitch);
            const Axis b = hingeAxis(image);
            EXPECT_EQ(b.x, m.det() * (m.a * a.x + m.b * a.y));
            EXPECT_EQ(b.y, m.det() * (m.c * a.x + m.d * a.y));
            const Orientation yaw{d, HingeKind::Yaw};
            EXPECT_EQ(transformed(yaw, s), (Orientation{transformed(d, s), HingeKind::Yaw}));
        }
    }
}

TEST(ShapeKey, TransformedKeepsNameModulesAndUndoes)
{
    Organism o = shapeFromGrid("name: chiral\ndescription: no symmetry\n" + std::string(kChiral));
    for (SquareSymmetry s : allSquareSymmetries()) {
        const Organism image = transformed(o, s);
        EXPECT_EQ(image.name(), "chiral");
        EXPECT_EQ(image.description(), "no symmetry");
        EXPECT_EQ(image.moduleCount(), o.moduleCount());
        EXPECT_TRUE(test::isConnected(image));
    }
    EXPECT_EQ(transformed(transformed(o, SquareSymmetry::Rotate90), SquareSymmetry::Rotate270).canonicalGrid(),
              o.canonicalGrid());
    for (SquareSymmetry s : {SquareSymmetry::MirrorX, SquareSymmetry::MirrorY, SquareSymmetry::MirrorDiagonal,
                             SquareSymmetry::MirrorAntiDiagonal, SquareSymmetry::Rotate180})
        EXPECT_EQ(transformed(transformed(o, s), s).canonicalGrid(), o.canonicalGrid());
    EXPECT_EQ(gridsOf(o, allSquareSymmetries()).size(), 8u);
}

TEST(ShapeKey, ForwardTaskMirrorsAndTurnedAroundAreOneCandidate)
{
    // Forward or backward along x: a mirror image walks the same line with
    // the mirrored gait, the robot turned around walks it the other way.
    const Organism o = shapeFromGrid(kChiral);
    EXPECT_EQ(symmetryFor(Task::Forward), ShapeSymmetry::AlongAxis);
    EXPECT_EQ(symmetryFor(Task::Backward), ShapeSymmetry::AlongAxis);
    const std::string key = shapeKey(o, ShapeSymmetry::AlongAxis);
    for (SquareSymmetry s :
         {SquareSymmetry::Identity, SquareSymmetry::Rotate180, SquareSymmetry::MirrorX, SquareSymmetry::MirrorY})
        EXPECT_EQ(shapeKey(transformed(o, s), ShapeSymmetry::AlongAxis), key) << static_cast<int>(s);
    // A quarter turn or a diagonal mirror puts another side forward.
    for (SquareSymmetry s : {SquareSymmetry::Rotate90, SquareSymmetry::Rotate270, SquareSymmetry::MirrorDiagonal,
                             SquareSymmetry::MirrorAntiDiagonal})
        EXPECT_NE(shapeKey(transformed(o, s), ShapeSymmetry::AlongAxis), key) << static_cast<int>(s);
    // The key is the least grid of the class, and canonicalShape lies there.
    const std::set<std::string> grids = gridsOf(o, symmetriesOf(ShapeSymmetry::AlongAxis));
    EXPECT_EQ(key, *grids.begin());
    EXPECT_EQ(canonicalShape(o, ShapeSymmetry::AlongAxis).canonicalGrid(), key);
}

TEST(ShapeKey, SnakeAlongXAndAlongYAreTwoCandidates)
{
    const Organism alongX = shapeFromGrid(">>>>>\n");
    const Organism alongY = shapeFromGrid("^\n^\n^\n^\n^\n");
    EXPECT_NE(shapeKey(alongX, ShapeSymmetry::AlongAxis), shapeKey(alongY, ShapeSymmetry::AlongAxis));
    EXPECT_EQ(shapeKey(alongX, ShapeSymmetry::Turning), shapeKey(alongY, ShapeSymmetry::Turning));
    // Turned around, the snake is the same candidate: '<' heads west.
    EXPECT_EQ(shapeKey(shapeFromGrid("<<<<<\n"), ShapeSymmetry::AlongAxis), shapeKey(alongX, ShapeSymmetry::AlongAxis));
    // Yaw and pitch are different robots under every symmetry.
    EXPECT_NE(shapeKey(shapeFromGrid("EEEEE\n"), ShapeSymmetry::AlongAxis), shapeKey(alongX, ShapeSymmetry::AlongAxis));
}

TEST(ShapeKey, TurningTasksKeepRotationsApartFromMirrors)
{
    // Turning left, a mirror image would turn right.
    const Organism o = shapeFromGrid(kChiral);
    EXPECT_EQ(symmetryFor(Task::RotateLeft), ShapeSymmetry::Turning);
    EXPECT_EQ(symmetryFor(Task::RotateRight), ShapeSymmetry::Turning);
    const std::string key = shapeKey(o, ShapeSymmetry::Turning);
    for (SquareSymmetry s :
         {SquareSymmetry::Identity, SquareSymmetry::Rotate90, SquareSymmetry::Rotate180, SquareSymmetry::Rotate270})
        EXPECT_EQ(shapeKey(transformed(o, s), ShapeSymmetry::Turning), key);
    for (SquareSymmetry s : {SquareSymmetry::MirrorX, SquareSymmetry::MirrorY, SquareSymmetry::MirrorDiagonal,
                             SquareSymmetry::MirrorAntiDiagonal})
        EXPECT_NE(shapeKey(transformed(o, s), ShapeSymmetry::Turning), key);
}

TEST(ShapeKey, ShippedRobotsKeepTheirKeyWhereverTheyFace)
{
    // The thesis's cross and s-shape under their own class's symmetries.
    const Organism cross = shapeFromGrid(".^.\n>>>\n.v.\n");
    const Organism sShape = shapeFromGrid(">>.\n.v.\n.>>\n");
    for (const Organism *o : {&cross, &sShape})
        for (SquareSymmetry s : symmetriesOf(ShapeSymmetry::AlongAxis))
            EXPECT_EQ(shapeKey(transformed(*o, s), ShapeSymmetry::AlongAxis), shapeKey(*o, ShapeSymmetry::AlongAxis));
    EXPECT_NE(shapeKey(cross, ShapeSymmetry::AlongAxis), shapeKey(sShape, ShapeSymmetry::AlongAxis));
}

TEST(ShapeKey, FootprintKeyIgnoresOrientationsAndAllEightSymmetries)
{
    const Organism o = shapeFromGrid(kChiral);
    const std::string key = footprintKey(o);
    for (SquareSymmetry s : allSquareSymmetries())
        EXPECT_EQ(footprintKey(transformed(o, s)), key);
    EXPECT_EQ(footprintKey(shapeFromGrid("NN.\n.EE\n.<.\n")), key);
    // The least of the eight '#' pictures ('\n' sorts before '#').
    EXPECT_EQ(footprintKey(shapeFromGrid(">>>\n")), "#\n#\n#\n");
    EXPECT_EQ(footprintKey(shapeFromGrid(">.\n>>\n")), "#\n##\n");
    EXPECT_EQ(footprintKey(std::vector<std::pair<int, int>>{{5, 7}, {6, 7}, {6, 8}}), "#\n##\n");
    // The S and the L tetromino are two footprints.
    EXPECT_NE(footprintKey(shapeFromGrid(">>.\n.>>\n")), footprintKey(shapeFromGrid(">>>\n>..\n")));
}

} // namespace
} // namespace loco
