// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shapeenumeration.h"

#include <array>
#include <compare>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace loco {

// An orientation's index in an OrientationSet ('>' '^' '<' 'v' 'E' 'N' 'W'
// 'S' are 0..7), and back.
int orientationDigit(Orientation o);
Orientation orientationOfDigit(int digit);

// A fixed footprint (its index in a PlacementTable) with one orientation
// digit per cell, packed three bits a cell in the footprint's reading order.
// Comparing two is far cheaper than building and comparing their grids,
// and any strict order picks one placement per class as well as another.
struct Placement
{
    int footprint = 0;
    std::uint64_t digits = 0;
    auto operator<=>(const Placement &) const = default;
};

// The enumeration's tables (docs/shapes.md, "How the enumeration works"):
// every fixed footprint of a size, and for each symmetry of a group the
// footprint it lands on, where each cell goes and what each orientation
// becomes, so that a placement's image is a few shifts.
class PlacementTable final
{
public:
    // At most kMaxEnumeratedModules modules (the digits fill 3 bits each).
    PlacementTable(int modules, ShapeSymmetry symmetry);

    int modules() const { return m_modules; }
    const std::vector<Footprint> &footprints() const { return m_footprints; }
    // Image 0 is the identity.
    std::size_t symmetryCount() const { return m_symmetries.size(); }

    Placement image(const Placement &p, std::size_t symmetry) const;
    std::string grid(const Placement &p) const; // its canonicalGrid()
    Organism organism(const Placement &p) const;

    // Whether no symmetry of the group takes an allowed orientation to one
    // that is not.
    bool closedUnder(const OrientationSet &allowed) const;
    static unsigned maskOf(const OrientationSet &allowed); // bit d for digit d
    bool usesOnly(const Placement &p, unsigned mask) const;

    // Calls `found` for the one placement of every class that is least
    // among its images with allowed orientations, footprint by footprint;
    // `found` returns false to stop.
    void forEachLeast(const OrientationSet &allowed, const std::function<bool(const Placement &)> &found) const;

private:
    struct Image
    {
        int target = 0;
        std::vector<int> shift; // bit position of each cell's digit in the image
    };
    struct GridTemplate
    {
        std::string text;                 // the grid with 'X' in every cell
        std::vector<std::size_t> offsets; // each cell's character, in reading order
    };

    int m_modules;
    std::vector<SquareSymmetry> m_symmetries;
    std::vector<Footprint> m_footprints;
    std::vector<GridTemplate> m_templates;
    std::vector<std::array<int, 8>> m_orientationImage; // per symmetry: digit -> its image
    std::vector<std::vector<Image>> m_images;           // per symmetry, per footprint
};

} // namespace loco
