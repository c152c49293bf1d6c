// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shapekey.h"

#include "organism/organism.h"
#include "result.h"

#include <bitset>
#include <functional>
#include <string>
#include <vector>

namespace loco {

// Which of the eight module orientations ('>' '^' '<' 'v' 'E' 'N' 'W' 'S')
// candidate shapes may use. Bit i is orientation i in that order.
class OrientationSet final
{
public:
    static OrientationSet all();
    static OrientationSet pitchOnly();
    // From grid characters, e.g. "><^v" or "all"; an error names the
    // character (no file: the caller names the option).
    static Result<OrientationSet> parse(const std::string &text);

    bool allows(Orientation o) const;
    void allow(Orientation o, bool on = true);
    int count() const;
    std::vector<Orientation> orientations() const; // in the order above
    std::string text() const;                      // the characters, "all" for all eight
    bool operator==(const OrientationSet &) const = default;

private:
    std::bitset<8> m_bits;
};

// Footprints: the cells of a connected shape, as a module-less organism
// would hold them (row, column pairs from the top-left corner).
struct Footprint
{
    std::vector<std::pair<int, int>> cells; // (row, col), sorted, bounding box at 0, 0
    std::string key;                         // footprintKey of any organism on these cells
};

// Every free polyomino of `modules` cells (one per class under the eight
// symmetries), in key order: 1, 1, 2, 5, 12, 35 for 1..6 cells.
std::vector<Footprint> freeFootprints(int modules);
// Every fixed polyomino (no symmetry applied): 1, 2, 6, 19, 63, 216; in
// key order, then by their own cells. Footprints that would not fit the
// format's 32 x 32 cells are left out.
std::vector<Footprint> fixedFootprints(int modules);

struct FootprintRobots
{
    std::string footprint; // Footprint::key
    long long robots = 0;  // distinct robots (shapeKey) on this footprint
};

struct ShapeCounts
{
    int modules = 0;
    long long fixedFootprints = 0;
    long long freeFootprints = 0;
    long long placements = 0; // fixed footprints x orientations^modules
    long long robots = 0;     // distinct shapeKeys
    std::vector<FootprintRobots> perFootprint; // in freeFootprints order
};

// The most modules forEachShape and countShapes take; more is a broken
// precondition, so a caller checks a user's N. Time grows with the
// placements, fixed footprints x allowed^N: six modules with all eight
// orientations are 57 million (seconds to count), eight with pitch only 179
// million, seven with all eight 1.6 billion.
inline constexpr int kMaxEnumeratedModules = 10;

// Exhaustive: every distinct robot of exactly `modules` modules with the
// allowed orientations under `symmetry`, each once, as its canonicalShape, in
// a fixed order (by key). `visit` returns false to stop. Feasible to about
// five modules with all eight orientations (two million placements).
// When the allowed set is not closed under the symmetry (only '^', say:
// a mirror turns it into 'v'), the robot visited is the least of its
// placements that use allowed orientations only; its shapeKey is the same.
void forEachShape(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry,
                  const std::function<bool(const Organism &)> &visit);
ShapeCounts countShapes(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry);

} // namespace loco
