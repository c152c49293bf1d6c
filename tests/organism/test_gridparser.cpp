// SPDX-License-Identifier: GPL-3.0-or-later
#include "organism/gridfile.h"
#include "organism/gridlimits.h"
#include "organism/gridparser.h"
#include "organism/parametercounts.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace loco {
namespace {

const std::string kRobots = std::string(LOCO_SOURCE_DIR) + "/robots/";

std::string errorText(const GridParseResult &result)
{
    std::string text;
    for (const Error &e : result.errors)
        text += e.toString() + "\n";
    return text;
}

Organism parseOk(std::string_view text, const std::string &fileName = "test.grid")
{
    GridParseResult result = parseGrid(text, fileName);
    EXPECT_TRUE(result.ok()) << errorText(result);
    return result.organism;
}

std::vector<int> neighborIds(const Organism &o, int id)
{
    std::vector<int> ids;
    for (const Neighbor &n : o.neighbors(id))
        ids.push_back(n.moduleId);
    return ids;
}

std::vector<Direction> neighborSides(const Organism &o, int id)
{
    std::vector<Direction> sides;
    for (const Neighbor &n : o.neighbors(id))
        sides.push_back(n.side);
    return sides;
}

std::string repeat(std::string_view s, int n)
{
    std::string out;
    for (int i = 0; i < n; ++i)
        out += s;
    return out;
}

TEST(GridParser, Snake5FromRobotsDirectory)
{
    const GridParseResult result = loadGridFile(kRobots + "snake5.grid");
    ASSERT_TRUE(result.ok()) << errorText(result);
    const Organism &o = result.organism;
    EXPECT_EQ(o.name(), "snake5");
    EXPECT_EQ(o.description(),
              "Five modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6).");
    EXPECT_EQ(o.moduleCount(), 5);
    EXPECT_EQ(o.rows(), 1);
    EXPECT_EQ(o.columns(), 5);
    EXPECT_EQ(o.canonicalGrid(), ">>>>>\n");
    for (const Module &m : o.modules()) {
        EXPECT_EQ(m.row, 0);
        EXPECT_EQ(m.col, m.id - 1);
        EXPECT_EQ(m.orientation, (Orientation{Direction::East, HingeKind::Pitch}));
        EXPECT_EQ(m.sourceLine, 5);
        EXPECT_EQ(m.sourceColumn, m.id);
    }
}

TEST(GridParser, EveryShippedRobotParses)
{
    const std::map<std::string, std::pair<int, std::string>> expected{
        {"cross", {5, ".^\n>>>\n.v\n"}},
        {"lizard", {10, ".^..^\nEEEEEE\n.v..v\n"}},
        {"quadruped", {16, "^..^\n^..^\n^..^\n>>>>\nv..v\nv..v\nv..v\n"}},
        {"s-shape", {5, ">>\n.v\n.>>\n"}},
        {"snake3", {3, ">>>\n"}},
        {"snake4", {4, ">>>>\n"}},
        {"snake5", {5, ">>>>>\n"}},
    };
    for (const auto &[stem, shape] : expected) {
        SCOPED_TRACE(stem);
        const GridParseResult result = loadGridFile(kRobots + stem + ".grid");
        ASSERT_TRUE(result.ok()) << errorText(result);
        EXPECT_EQ(result.organism.name(), stem);
        EXPECT_FALSE(result.organism.description().empty());
        EXPECT_EQ(result.organism.moduleCount(), shape.first);
        EXPECT_EQ(result.organism.canonicalGrid(), shape.second);
    }
}

TEST(GridParser, NameFallsBackToFileStem)
{
    EXPECT_EQ(parseOk(">>\n", "some/dir/worm.grid").name(), "worm");
    EXPECT_EQ(parseOk(">>\n", "worm.grid").name(), "worm");
    EXPECT_EQ(parseOk(">>\n", "dir/worm.txt").name(), "worm.txt");
    EXPECT_EQ(parseOk(">>\n", "").name(), "unnamed");
    EXPECT_EQ(parseOk(">>\n", "dir/").name(), "unnamed");
    EXPECT_EQ(parseOk("name: given\n>>\n", "dir/worm.grid").name(), "given");
}

TEST(GridParser, HeaderKeysAreCaseInsensitiveAndValuesTrimmed)
{
    const Organism o = parseOk("FORMAT: 1\nName:   my robot  \nDescription:\tA: b # not a comment\t\n"
                               "author: Someone\n>>\n");
    EXPECT_EQ(o.name(), "my robot");
    EXPECT_EQ(o.description(), "A: b # not a comment");
    EXPECT_EQ(o.moduleCount(), 2);
}

TEST(GridParser, HeaderMayBeIndentedAndHaveBlanksBeforeColon)
{
    const Organism o = parseOk("  name : spaced\n\tdescription :d\n>>\n");
    EXPECT_EQ(o.name(), "spaced");
    EXPECT_EQ(o.description(), "d");
}

TEST(GridParser, HeaderValueMayBeUtf8)
{
    const Organism o = parseOk("name: ještěrka\ndescription: \xE2\x86\x92 \xF0\x9F\xA6\x8E\n>>\n");
    EXPECT_EQ(o.name(), "ještěrka");
    EXPECT_EQ(o.description(), "\xE2\x86\x92 \xF0\x9F\xA6\x8E");
}

TEST(GridParser, HeaderValueAtLengthLimitIsAccepted)
{
    const std::string value(grid::kMaxHeaderValueChars, 'a');
    EXPECT_EQ(parseOk("name: " + value + "\n>>\n").name(), value);
}

TEST(GridParser, EmptyDescriptionIsAllowed)
{
    EXPECT_EQ(parseOk("description:\n>>\n").description(), "");
}

TEST(GridParser, CrlfLineEndingsGiveTheSameOrganism)
{
    const std::string lf = "# comment\nname: crlf\ndescription: d\n\n.^.\n>>>\n.v.\n";
    std::string crlf;
    for (char c : lf)
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const Organism a = parseOk(lf);
    const Organism b = parseOk(crlf);
    EXPECT_EQ(b.name(), "crlf");
    EXPECT_EQ(b.description(), "d");
    EXPECT_EQ(a.canonicalGrid(), b.canonicalGrid());
    EXPECT_EQ(a.contentHash(), b.contentHash());
    for (const Module &m : b.modules()) {
        EXPECT_EQ(m.sourceLine, a.module(m.id).sourceLine);
        EXPECT_EQ(m.sourceColumn, a.module(m.id).sourceColumn);
    }
}

TEST(GridParser, Utf8BomIsSkipped)
{
    const Organism withHeader = parseOk("\xEF\xBB\xBFname: bom\n>>\n");
    EXPECT_EQ(withHeader.name(), "bom");
    const Organism gridFirst = parseOk("\xEF\xBB\xBF>>\n");
    EXPECT_EQ(gridFirst.canonicalGrid(), ">>\n");
    EXPECT_EQ(gridFirst.module(1).sourceLine, 1);
    EXPECT_EQ(gridFirst.module(1).sourceColumn, 1);
}

TEST(GridParser, BomOnlyAtFileStart)
{
    const GridParseResult result = parseGrid(">>\n\xEF\xBB\xBF>>\n", "t.grid");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().line, 2);
    EXPECT_EQ(result.errors.front().column, 1);
}

TEST(GridParser, NoFinalNewlineIsFine)
{
    EXPECT_EQ(parseOk("name: x\n>>>").canonicalGrid(), ">>>\n");
}

TEST(GridParser, RaggedRows)
{
    const Organism o = parseOk(">\n>>>\n>\n>>\n");
    EXPECT_EQ(o.rows(), 4);
    EXPECT_EQ(o.columns(), 3);
    EXPECT_EQ(o.canonicalGrid(), ">\n>>>\n>\n>>\n");
    EXPECT_EQ(o.moduleCount(), 7);
}

TEST(GridParser, TrailingSpacesAndTabsAreIgnored)
{
    const Organism o = parseOk(">>  \t \n>> \r\n");
    EXPECT_EQ(o.canonicalGrid(), ">>\n>>\n");
    EXPECT_EQ(o.columns(), 2);
}

TEST(GridParser, SpacesAndDotsAreEmptyCells)
{
    const Organism o = parseOk("  ^\n. >\n");
    EXPECT_EQ(o.canonicalGrid(), "^\n>\n");
    EXPECT_EQ(o.columns(), 1);
    EXPECT_EQ(o.module(1).sourceColumn, 3);
    EXPECT_EQ(o.module(2).sourceColumn, 3);
}

TEST(GridParser, BoundingBoxIsShiftedToTopLeft)
{
    const Organism o = parseOk("....\n....\n..>>\n...v\n");
    EXPECT_EQ(o.rows(), 2);
    EXPECT_EQ(o.columns(), 2);
    EXPECT_EQ(o.module(1).row, 0);
    EXPECT_EQ(o.module(1).col, 0);
    EXPECT_EQ(o.module(3).row, 1);
    EXPECT_EQ(o.module(3).col, 1);
    EXPECT_EQ(o.module(3).sourceLine, 4);
    EXPECT_EQ(o.module(3).sourceColumn, 4);
    EXPECT_EQ(o.canonicalGrid(), ">>\n.v\n");
}

TEST(GridParser, Comments)
{
    const Organism o = parseOk("# full-line comment\n"
                               "   # indented comment\n"
                               "name: c # part of the value\n"
                               ">># right after a cell\n"
                               "# comment lines inside the grid are not rows\n"
                               ">>   # after spaces x y z\n"
                               "#>>>>>>\n");
    EXPECT_EQ(o.name(), "c # part of the value");
    EXPECT_EQ(o.canonicalGrid(), ">>\n>>\n");
    EXPECT_EQ(o.module(3).sourceLine, 6);
}

TEST(GridParser, CommentHidesWhatFollows)
{
    EXPECT_EQ(parseOk(">>#x\t\xFF EEE\n").canonicalGrid(), ">>\n");
}

TEST(GridParser, BlankLinesAroundTheGrid)
{
    const Organism o = parseOk("\n\nname: b\n\n   \n>>\n\n\n  \n");
    EXPECT_EQ(o.rows(), 1);
    EXPECT_EQ(o.canonicalGrid(), ">>\n");
}

TEST(GridParser, BlankLineInsideTheGridIsAnEmptyRow)
{
    const GridParseResult result = parseGrid(">\n\n>\n", "t.grid");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.organism.rows(), 3);
    EXPECT_EQ(result.organism.module(2).row, 2);
}

TEST(GridParser, EveryOrientationCharacter)
{
    const Organism o = parseOk("><^vENWS\n");
    struct Expect
    {
        char c;
        Direction head;
        HingeKind kind;
        Axis axis;
        std::string_view axisText;
    };
    const std::vector<Expect> expected{
        {'>', Direction::East, HingeKind::Pitch, {0, -1, 0}, "-y"},
        {'<', Direction::West, HingeKind::Pitch, {0, 1, 0}, "+y"},
        {'^', Direction::North, HingeKind::Pitch, {1, 0, 0}, "+x"},
        {'v', Direction::South, HingeKind::Pitch, {-1, 0, 0}, "-x"},
        {'E', Direction::East, HingeKind::Yaw, {0, 0, 1}, "+z"},
        {'N', Direction::North, HingeKind::Yaw, {0, 0, 1}, "+z"},
        {'W', Direction::West, HingeKind::Yaw, {0, 0, 1}, "+z"},
        {'S', Direction::South, HingeKind::Yaw, {0, 0, 1}, "+z"},
    };
    ASSERT_EQ(o.moduleCount(), 8);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const Expect &e = expected[i];
        SCOPED_TRACE(std::string(1, e.c));
        const Module &m = o.module(static_cast<int>(i) + 1);
        EXPECT_EQ(m.orientation.head, e.head);
        EXPECT_EQ(m.orientation.kind, e.kind);
        EXPECT_EQ(orientationChar(m.orientation), e.c);
        EXPECT_EQ(orientationFromChar(e.c), m.orientation);
        EXPECT_EQ(hingeAxis(m.orientation), e.axis);
        EXPECT_EQ(axisName(hingeAxis(m.orientation)), e.axisText);
        EXPECT_EQ(kindName(m.orientation.kind), e.kind == HingeKind::Pitch ? "pitch" : "yaw");
    }
    EXPECT_EQ(orientationFromChar('e'), std::nullopt);
    EXPECT_EQ(orientationFromChar('V'), std::nullopt);
    EXPECT_EQ(orientationFromChar('.'), std::nullopt);
}

TEST(GridParser, PitchAxisIsHorizontalAndPerpendicularToHead)
{
    for (Direction d : kAllDirections) {
        const Axis a = hingeAxis({d, HingeKind::Pitch});
        EXPECT_EQ(a.z, 0);
        EXPECT_EQ(a.x * columnStep(d) + a.y * -rowStep(d), 0) << directionName(d);
        EXPECT_EQ(std::abs(a.x) + std::abs(a.y), 1);
    }
}

TEST(GridParser, ModulesAreNumberedInReadingOrder)
{
    const Organism o = parseOk("name: cross\n.^.\n>>>\n.v.\n");
    const std::vector<std::pair<int, int>> cells{{0, 1}, {1, 0}, {1, 1}, {1, 2}, {2, 1}};
    ASSERT_EQ(o.moduleCount(), 5);
    for (int id = 1; id <= 5; ++id) {
        const Module &m = o.module(id);
        EXPECT_EQ(m.id, id);
        EXPECT_EQ(m.row, cells[static_cast<std::size_t>(id - 1)].first);
        EXPECT_EQ(m.col, cells[static_cast<std::size_t>(id - 1)].second);
        EXPECT_EQ(m.sourceLine, 2 + m.row);
        EXPECT_EQ(m.sourceColumn, 1 + m.col);
        EXPECT_EQ(o.moduleAt(m.row, m.col), id);
    }
    EXPECT_EQ(o.moduleAt(0, 0), std::nullopt);
    EXPECT_EQ(o.moduleAt(5, 5), std::nullopt);
    EXPECT_EQ(o.module(1).orientation.head, Direction::North);
    EXPECT_EQ(o.module(5).orientation.head, Direction::South);
}

TEST(GridParser, OrganismConstructorRenumbersInReadingOrder)
{
    const Orientation yaw{Direction::East, HingeKind::Yaw};
    const Organism o("n", "d", {{9, 5, 7, yaw, 0, 0}, {3, 4, 8, yaw, 0, 0}, {1, 4, 7, yaw, 0, 0}});
    EXPECT_EQ(o.canonicalGrid(), "EE\nE\n");
    EXPECT_EQ(o.module(1).row, 0);
    EXPECT_EQ(o.module(1).col, 0);
    EXPECT_EQ(o.module(2).col, 1);
    EXPECT_EQ(o.module(3).row, 1);
}

TEST(GridParser, NeighboursInEastNorthWestSouthOrder)
{
    const Organism o = parseOk(".^.\n>>>\n.v.\n");
    EXPECT_EQ(neighborIds(o, 3), (std::vector<int>{4, 1, 2, 5}));
    EXPECT_EQ(neighborSides(o, 3),
              (std::vector<Direction>{Direction::East, Direction::North, Direction::West, Direction::South}));
    EXPECT_EQ(neighborIds(o, 1), std::vector<int>{3});
    EXPECT_EQ(neighborSides(o, 1), std::vector<Direction>{Direction::South});
    EXPECT_EQ(neighborIds(o, 2), std::vector<int>{3});
    EXPECT_EQ(neighborSides(o, 2), std::vector<Direction>{Direction::East});
    EXPECT_EQ(neighborIds(o, 4), std::vector<int>{3});
    EXPECT_EQ(neighborSides(o, 4), std::vector<Direction>{Direction::West});
    EXPECT_EQ(neighborIds(o, 5), std::vector<int>{3});
    EXPECT_EQ(neighborSides(o, 5), std::vector<Direction>{Direction::North});
}

TEST(GridParser, DiagonalCellsAreNotNeighbours)
{
    const Organism o = parseOk(">>\n.>\n");
    EXPECT_EQ(neighborIds(o, 1), std::vector<int>{2});
    EXPECT_EQ(neighborIds(o, 2), (std::vector<int>{1, 3}));
    EXPECT_EQ(neighborIds(o, 3), std::vector<int>{2});
}

TEST(GridParser, QuadrupedSpineAndLegs)
{
    const GridParseResult result = loadGridFile(kRobots + "quadruped.grid");
    ASSERT_TRUE(result.ok()) << errorText(result);
    const Organism &o = result.organism;
    for (int id = 7; id <= 10; ++id) {
        EXPECT_EQ(o.module(id).row, 3);
        EXPECT_EQ(orientationChar(o.module(id).orientation), '>');
    }
    EXPECT_EQ(neighborIds(o, 7), (std::vector<int>{8, 5, 11}));
    EXPECT_EQ(neighborIds(o, 8), (std::vector<int>{9, 7}));
    EXPECT_EQ(neighborIds(o, 1), std::vector<int>{3});
    EXPECT_EQ(neighborIds(o, 16), std::vector<int>{14});
}

TEST(GridParser, SizeLimitsAreInclusive)
{
    const std::string row32 = repeat(">", grid::kMaxColumns);
    EXPECT_EQ(parseOk(row32 + "\n").columns(), grid::kMaxColumns);
    EXPECT_EQ(parseOk(row32 + "      # spaces past the limit are fine\n").columns(), grid::kMaxColumns);
    EXPECT_EQ(parseOk(repeat("v\n", grid::kMaxRows)).rows(), grid::kMaxRows);
    const Organism full = parseOk(repeat(row32 + "\n", grid::kMaxModules / grid::kMaxColumns));
    EXPECT_EQ(full.moduleCount(), grid::kMaxModules);
    const Organism wideAndTall = parseOk(repeat("v\n", grid::kMaxRows - 1) + row32 + "\n");
    EXPECT_EQ(wideAndTall.rows(), grid::kMaxRows);
    EXPECT_EQ(wideAndTall.columns(), grid::kMaxColumns);
    EXPECT_EQ(wideAndTall.moduleCount(), grid::kMaxRows - 1 + grid::kMaxColumns);
}

TEST(GridParser, ParameterCounts)
{
    EXPECT_EQ(parameterCounts(5).sine, 15);
    EXPECT_EQ(parameterCounts(5).nonlinear, 55);
    EXPECT_EQ(parameterCounts(5).fbNonlinear, 35);
    EXPECT_EQ(parameterCounts(16).sine, 48);
    EXPECT_EQ(parameterCounts(16).nonlinear, 528);
    EXPECT_EQ(parameterCounts(16).fbNonlinear, 288);
}

TEST(GridParser, ErrorToString)
{
    EXPECT_EQ((Error{"a.grid", 3, 7, "bad"}).toString(), "a.grid:3:7: bad");
    EXPECT_EQ((Error{"a.grid", 3, 0, "bad"}).toString(), "a.grid:3:1: bad");
    EXPECT_EQ((Error{"a.grid", 0, 0, "bad"}).toString(), "a.grid: bad");
}

} // namespace
} // namespace loco
