// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapes/shapeenumeration.h"

#include "shapetestsupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace loco {
namespace {

using Cell = std::pair<int, int>;

std::vector<Cell> normalisedCells(std::vector<Cell> cells)
{
    int minRow = cells.front().first, minCol = cells.front().second;
    for (const auto &[r, c] : cells) {
        minRow = std::min(minRow, r);
        minCol = std::min(minCol, c);
    }
    for (auto &[r, c] : cells) {
        r -= minRow;
        c -= minCol;
    }
    std::sort(cells.begin(), cells.end());
    return cells;
}

Orientation movedOrientation(const test::Matrix2 &m, Orientation o)
{
    return {test::applyToDirection(m, o.head), o.kind};
}

// Burnside's lemma, written apart from the enumeration: the number of
// classes is the mean over the group of the placements each symmetry
// leaves as they are. A symmetry g fixes a placement when it maps the
// footprint onto itself (up to a shift) and every cell's orientation, moved
// by g, is the orientation of the cell it lands on; around a cycle of L
// cells that leaves one free choice, an o with g^L(o) = o.
long long burnsideRobots(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry)
{
    long long fixedTotal = 0;
    const auto group = symmetriesOf(symmetry);
    const std::vector<Orientation> choices = allowed.orientations();
    for (const Footprint &f : fixedFootprints(modules)) {
        for (SquareSymmetry s : group) {
            const test::Matrix2 m = test::matrixOf(s);
            std::vector<Cell> moved;
            for (const Cell &c : f.cells)
                moved.push_back(test::applyToCell(m, c));
            const std::vector<Cell> image = normalisedCells(moved);
            if (image != f.cells)
                continue;
            // The shift that normalised the image, to find where each cell goes.
            int minRow = moved.front().first, minCol = moved.front().second;
            for (const auto &[r, c] : moved) {
                minRow = std::min(minRow, r);
                minCol = std::min(minCol, c);
            }
            std::vector<std::size_t> to(f.cells.size());
            for (std::size_t k = 0; k < f.cells.size(); ++k) {
                const Cell target{moved[k].first - minRow, moved[k].second - minCol};
                to[k] = static_cast<std::size_t>(std::find(f.cells.begin(), f.cells.end(), target) - f.cells.begin());
            }
            long long fixedHere = 1;
            std::vector<bool> seen(f.cells.size(), false);
            for (std::size_t start = 0; start < f.cells.size(); ++start) {
                if (seen[start])
                    continue;
                int length = 0;
                for (std::size_t k = start; !seen[k]; k = to[k]) {
                    seen[k] = true;
                    ++length;
                }
                long long ways = 0;
                for (Orientation o : choices) {
                    Orientation p = o;
                    for (int i = 0; i < length; ++i)
                        p = movedOrientation(m, p);
                    if (p == o)
                        ++ways;
                }
                fixedHere *= ways;
            }
            fixedTotal += fixedHere;
        }
    }
    EXPECT_EQ(fixedTotal % static_cast<long long>(group.size()), 0);
    return fixedTotal / static_cast<long long>(group.size());
}

// Every placement built as an organism, keyed by the public shapeKey.
std::set<std::string> bruteForceKeys(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry)
{
    std::set<std::string> keys;
    const std::vector<Orientation> choices = allowed.orientations();
    for (const Footprint &f : fixedFootprints(modules)) {
        std::vector<std::size_t> digit(f.cells.size(), 0);
        for (;;) {
            std::vector<Module> ms;
            for (std::size_t k = 0; k < f.cells.size(); ++k) {
                Module m;
                m.row = f.cells[k].first;
                m.col = f.cells[k].second;
                m.orientation = choices[digit[k]];
                ms.push_back(m);
            }
            keys.insert(shapeKey(Organism("p", {}, std::move(ms)), symmetry));
            std::size_t k = 0;
            while (k < digit.size() && ++digit[k] == choices.size())
                digit[k++] = 0;
            if (k == digit.size())
                break;
        }
    }
    return keys;
}

std::vector<Organism> visitAll(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry)
{
    std::vector<Organism> visited;
    forEachShape(modules, allowed, symmetry, [&](const Organism &o) {
        visited.push_back(o);
        return true;
    });
    return visited;
}

TEST(ShapeEnumeration, FootprintsAreThePolyominoes)
{
    // Fixed and free polyominoes (OEIS A001168, A000105).
    const std::vector<long long> fixedCounts{1, 2, 6, 19, 63, 216, 760};
    const std::vector<long long> freeCounts{1, 1, 2, 5, 12, 35, 108};
    for (int n = 1; n <= 7; ++n) {
        const std::vector<Footprint> fixed = fixedFootprints(n);
        const std::vector<Footprint> free = freeFootprints(n);
        EXPECT_EQ(static_cast<long long>(fixed.size()), fixedCounts[static_cast<std::size_t>(n - 1)]) << n;
        EXPECT_EQ(static_cast<long long>(free.size()), freeCounts[static_cast<std::size_t>(n - 1)]) << n;
        std::set<std::vector<Cell>> distinct;
        std::set<std::string> freeKeys;
        for (const Footprint &f : free)
            freeKeys.insert(f.key);
        EXPECT_EQ(freeKeys.size(), free.size());
        EXPECT_TRUE(std::is_sorted(free.begin(), free.end(),
                                   [](const Footprint &a, const Footprint &b) { return a.key < b.key; }));
        for (const Footprint &f : fixed) {
            ASSERT_EQ(static_cast<int>(f.cells.size()), n);
            EXPECT_EQ(normalisedCells(f.cells), f.cells);
            distinct.insert(f.cells);
            std::vector<Module> ms;
            for (const Cell &c : f.cells) {
                Module m;
                m.row = c.first;
                m.col = c.second;
                ms.push_back(m);
            }
            const Organism o("f", {}, std::move(ms));
            EXPECT_TRUE(test::isConnected(o));
            EXPECT_EQ(footprintKey(o), f.key);
            EXPECT_TRUE(freeKeys.count(f.key));
        }
        EXPECT_EQ(distinct.size(), fixed.size());
    }
    EXPECT_TRUE(fixedFootprints(0).empty());
    EXPECT_TRUE(freeFootprints(0).empty());
}

TEST(ShapeEnumeration, RobotCountsAgreeWithBurnside)
{
    for (ShapeSymmetry symmetry : {ShapeSymmetry::AlongAxis, ShapeSymmetry::Turning}) {
        for (const OrientationSet &allowed : {OrientationSet::all(), OrientationSet::pitchOnly()}) {
            for (int n = 1; n <= 5; ++n) {
                const ShapeCounts counts = countShapes(n, allowed, symmetry);
                EXPECT_EQ(counts.robots, burnsideRobots(n, allowed, symmetry))
                    << n << " " << allowed.text() << " " << static_cast<int>(symmetry);
                long long placements = counts.fixedFootprints;
                for (int k = 0; k < n; ++k)
                    placements *= allowed.count();
                EXPECT_EQ(counts.placements, placements);
                long long sum = 0;
                for (const FootprintRobots &f : counts.perFootprint)
                    sum += f.robots;
                EXPECT_EQ(sum, counts.robots);
                EXPECT_EQ(static_cast<long long>(counts.perFootprint.size()), counts.freeFootprints);
            }
        }
    }
    // One module: '>' and '<' are one robot along the axis, '^' and 'v'
    // another, and the same for yaw.
    EXPECT_EQ(countShapes(1, OrientationSet::all(), ShapeSymmetry::AlongAxis).robots, 4);
    EXPECT_EQ(countShapes(1, OrientationSet::all(), ShapeSymmetry::Turning).robots, 2);
}

TEST(ShapeEnumeration, EveryRobotOnceWithItsKeyInKeyOrder)
{
    for (ShapeSymmetry symmetry : {ShapeSymmetry::AlongAxis, ShapeSymmetry::Turning}) {
        for (int n = 1; n <= 4; ++n) {
            const OrientationSet allowed = OrientationSet::all();
            const std::vector<Organism> visited = visitAll(n, allowed, symmetry);
            std::vector<std::string> keys;
            for (const Organism &o : visited) {
                ASSERT_EQ(o.moduleCount(), n);
                EXPECT_TRUE(test::isConnected(o));
                // Each is its own canonical shape.
                keys.push_back(shapeKey(o, symmetry));
                EXPECT_EQ(o.canonicalGrid(), keys.back());
            }
            EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
            EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end()) << "a key visited twice";
            EXPECT_EQ(static_cast<long long>(keys.size()), countShapes(n, allowed, symmetry).robots);
            // Two different placements share a key exactly when a symmetry
            // relates them: the public shapeKey over every placement gives
            // the same keys.
            const std::set<std::string> brute = bruteForceKeys(n, allowed, symmetry);
            EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()), brute) << n;
        }
    }
}

TEST(ShapeEnumeration, FiveModulesWithAllOrientationsExhaustively)
{
    // The largest enumeration a search starts from (two million
    // placements, about a second in a release build): each robot once.
    std::string previous;
    long long visited = 0;
    bool ordered = true;
    forEachShape(5, OrientationSet::all(), ShapeSymmetry::AlongAxis, [&](const Organism &o) {
        std::string grid = o.canonicalGrid();
        ordered = ordered && (visited == 0 || previous < grid);
        previous = std::move(grid);
        ++visited;
        return true;
    });
    EXPECT_TRUE(ordered);
    EXPECT_EQ(visited, burnsideRobots(5, OrientationSet::all(), ShapeSymmetry::AlongAxis));
    EXPECT_EQ(visited, countShapes(5, OrientationSet::all(), ShapeSymmetry::AlongAxis).robots);
}

TEST(ShapeEnumeration, PerFootprintCountsForFourModules)
{
    // All eight orientations along the axis: the straight tetromino gives
    // two families (along x and along y), the square one.
    const ShapeCounts counts = countShapes(4, OrientationSet::all(), ShapeSymmetry::AlongAxis);
    std::map<std::string, long long> robots;
    for (const FootprintRobots &f : counts.perFootprint)
        robots[f.footprint] = f.robots;
    std::map<std::string, long long> visited;
    forEachShape(4, OrientationSet::all(), ShapeSymmetry::AlongAxis, [&](const Organism &o) {
        ++visited[footprintKey(o)];
        return true;
    });
    EXPECT_EQ(robots, visited);
    EXPECT_EQ(robots.size(), 5u);
}

TEST(ShapeEnumeration, VisitStopsWhenAsked)
{
    int seen = 0;
    forEachShape(3, OrientationSet::all(), ShapeSymmetry::AlongAxis, [&](const Organism &) { return ++seen < 7; });
    EXPECT_EQ(seen, 7);
}

TEST(ShapeEnumeration, PitchOnlyShapesUsePitchOnly)
{
    for (const Organism &o : visitAll(4, OrientationSet::pitchOnly(), ShapeSymmetry::AlongAxis))
        for (const Module &m : o.modules())
            EXPECT_EQ(m.orientation.kind, HingeKind::Pitch);
    EXPECT_EQ(static_cast<long long>(bruteForceKeys(4, OrientationSet::pitchOnly(), ShapeSymmetry::AlongAxis).size()),
              countShapes(4, OrientationSet::pitchOnly(), ShapeSymmetry::AlongAxis).robots);
}

TEST(ShapeEnumeration, SetsNotClosedUnderTheSymmetryVisitAllowedPlacements)
{
    // Only '^': a mirror in y makes it 'v', so only mirrors in x relate two
    // all-'^' placements. Three modules: the straight ones along x and
    // along y, and the four Ls in two mirror pairs.
    const Result<OrientationSet> up = OrientationSet::parse("^");
    ASSERT_TRUE(up.ok());
    const std::vector<Organism> visited = visitAll(3, *up, ShapeSymmetry::AlongAxis);
    EXPECT_EQ(visited.size(), 4u);
    EXPECT_EQ(countShapes(3, *up, ShapeSymmetry::AlongAxis).robots, 4);
    std::set<std::string> keys;
    for (const Organism &o : visited) {
        keys.insert(shapeKey(o, ShapeSymmetry::AlongAxis));
        for (const Module &m : o.modules())
            EXPECT_EQ(orientationChar(m.orientation), '^');
    }
    EXPECT_EQ(keys.size(), 4u);
    EXPECT_EQ(keys, bruteForceKeys(3, *up, ShapeSymmetry::AlongAxis));
}

TEST(ShapeEnumeration, OrientationSetsParseAndPrint)
{
    EXPECT_EQ(OrientationSet::all().count(), 8);
    EXPECT_EQ(OrientationSet::all().text(), "all");
    EXPECT_EQ(OrientationSet::pitchOnly().text(), ">^<v");
    const Result<OrientationSet> some = OrientationSet::parse("vE>>");
    ASSERT_TRUE(some.ok());
    EXPECT_EQ(some->count(), 3);
    EXPECT_EQ(some->text(), ">vE");
    EXPECT_TRUE(some->allows({Direction::East, HingeKind::Yaw}));
    EXPECT_FALSE(some->allows({Direction::West, HingeKind::Yaw}));
    EXPECT_EQ(*OrientationSet::parse("all"), OrientationSet::all());
    EXPECT_EQ(*OrientationSet::parse("pitch"), OrientationSet::pitchOnly());
    EXPECT_EQ(*OrientationSet::parse("><^vENWS"), OrientationSet::all());
    const Result<OrientationSet> bad = OrientationSet::parse("><x");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("'x'"), std::string::npos) << bad.error().message;
    EXPECT_TRUE(bad.error().file.empty());
    EXPECT_FALSE(OrientationSet::parse("").ok());
    EXPECT_FALSE(OrientationSet::parse("> <").ok());
}

// The figures of docs/shapes.md, run by hand:
//   test_shapeenumeration --gtest_also_run_disabled_tests --gtest_filter='*CountTable*'
// Five modules with all eight orientations visits two million placements.
TEST(ShapeEnumeration, DISABLED_CountTable)
{
    for (int n = 1; n <= 5; ++n) {
        const ShapeCounts all = countShapes(n, OrientationSet::all(), ShapeSymmetry::AlongAxis);
        const ShapeCounts pitch = countShapes(n, OrientationSet::pitchOnly(), ShapeSymmetry::AlongAxis);
        const ShapeCounts turning = countShapes(n, OrientationSet::all(), ShapeSymmetry::Turning);
        const ShapeCounts turningPitch = countShapes(n, OrientationSet::pitchOnly(), ShapeSymmetry::Turning);
        std::printf("| %d | %lld | %lld | %lld | %lld | %lld | %lld | %lld | %lld |\n", n, all.fixedFootprints,
                    all.freeFootprints, all.placements, all.robots, pitch.placements, pitch.robots, turning.robots,
                    turningPitch.robots);
        for (std::size_t f = 0; f < all.perFootprint.size(); ++f) {
            std::string picture = all.perFootprint[f].footprint;
            std::replace(picture.begin(), picture.end(), '\n', '/');
            std::printf("    %-22s all %8lld  pitch %6lld\n", picture.c_str(), all.perFootprint[f].robots,
                        pitch.perFootprint[f].robots);
        }
    }
    const auto start = std::chrono::steady_clock::now();
    long long visited = 0;
    forEachShape(5, OrientationSet::all(), ShapeSymmetry::AlongAxis, [&](const Organism &) { return ++visited > 0; });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto countStart = std::chrono::steady_clock::now();
    const ShapeCounts five = countShapes(5, OrientationSet::all(), ShapeSymmetry::AlongAxis);
    const double countSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - countStart).count();
    std::printf("forEachShape(5, all): %lld robots in %.2f s; countShapes: %.2f s\n", visited, seconds, countSeconds);
    EXPECT_EQ(visited, five.robots);
    const auto sixStart = std::chrono::steady_clock::now();
    const ShapeCounts six = countShapes(6, OrientationSet::all(), ShapeSymmetry::AlongAxis);
    const double sixSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sixStart).count();
    std::printf("countShapes(6, all): %lld placements, %lld robots in %.2f s\n", six.placements, six.robots, sixSeconds);
    EXPECT_EQ(six.robots, burnsideRobots(6, OrientationSet::all(), ShapeSymmetry::AlongAxis));
}

} // namespace
} // namespace loco
