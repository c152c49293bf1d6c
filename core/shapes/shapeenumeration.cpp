// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapeenumeration.h"

#include "organism/gridlimits.h"
#include "placementtable.h"

#include <algorithm>
#include <climits>
#include <map>
#include <set>

namespace loco {

namespace {

using Cell = std::pair<int, int>;

// Shifted so the bounding box starts at 0, 0, in reading order.
std::vector<Cell> normalised(std::vector<Cell> cells)
{
    int minRow = INT_MAX, minCol = INT_MAX;
    for (const auto &[row, col] : cells) {
        minRow = std::min(minRow, row);
        minCol = std::min(minCol, col);
    }
    for (auto &[row, col] : cells) {
        row -= minRow;
        col -= minCol;
    }
    std::sort(cells.begin(), cells.end());
    return cells;
}

bool fitsGrid(const std::vector<Cell> &cells)
{
    for (const auto &[row, col] : cells)
        if (row >= grid::kMaxRows || col >= grid::kMaxColumns)
            return false;
    return true;
}

// Plain breadth-first growth: every polyomino of k + 1 cells is one of k
// cells with a side neighbour added, so growing every k-cell set by every
// free neighbour and keeping each normalised set once gives them all.
// Redelmeier's method avoids the set, but the set costs nothing at the
// sizes that can be enumerated with orientations (216 sets at six cells).
std::vector<std::vector<Cell>> fixedCellSets(int modules)
{
    if (modules < 1)
        return {};
    std::vector<std::vector<Cell>> level{{{0, 0}}};
    for (int size = 2; size <= modules; ++size) {
        std::set<std::vector<Cell>> next;
        for (const std::vector<Cell> &cells : level) {
            for (const Cell &cell : cells) {
                for (Direction d : kAllDirections) {
                    const Cell side{cell.first + rowStep(d), cell.second + columnStep(d)};
                    if (std::find(cells.begin(), cells.end(), side) != cells.end())
                        continue;
                    std::vector<Cell> grown = cells;
                    grown.push_back(side);
                    grown = normalised(std::move(grown));
                    if (fitsGrid(grown))
                        next.insert(std::move(grown));
                }
            }
        }
        level.assign(next.begin(), next.end());
    }
    return level;
}

} // namespace

OrientationSet OrientationSet::all()
{
    OrientationSet set;
    set.m_bits.set();
    return set;
}

OrientationSet OrientationSet::pitchOnly()
{
    OrientationSet set;
    for (int i = 0; i < 4; ++i)
        set.m_bits.set(static_cast<std::size_t>(i));
    return set;
}

Result<OrientationSet> OrientationSet::parse(const std::string &text)
{
    if (text == "all")
        return all();
    if (text == "pitch")
        return pitchOnly();
    if (text.empty())
        return plainError("no orientations given; expected module characters (> ^ < v E N W S), 'pitch' or 'all'");
    OrientationSet set;
    for (char c : text) {
        const std::optional<Orientation> o = orientationFromChar(c);
        if (!o) {
            const bool printable = static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f;
            std::string shown = printable ? std::string("'") + c + "'" : "a control or non-ASCII byte";
            return plainError("unknown orientation " + shown
                              + "; expected module characters (> ^ < v E N W S), 'pitch' or 'all'");
        }
        set.allow(*o);
    }
    return set;
}

bool OrientationSet::allows(Orientation o) const
{
    return m_bits.test(static_cast<std::size_t>(orientationDigit(o)));
}

void OrientationSet::allow(Orientation o, bool on)
{
    m_bits.set(static_cast<std::size_t>(orientationDigit(o)), on);
}

int OrientationSet::count() const
{
    return static_cast<int>(m_bits.count());
}

std::vector<Orientation> OrientationSet::orientations() const
{
    std::vector<Orientation> result;
    for (int i = 0; i < 8; ++i)
        if (m_bits.test(static_cast<std::size_t>(i)))
            result.push_back(orientationOfDigit(i));
    return result;
}

std::string OrientationSet::text() const
{
    if (m_bits.all())
        return "all";
    std::string text;
    for (Orientation o : orientations())
        text += orientationChar(o);
    return text;
}

std::vector<Footprint> fixedFootprints(int modules)
{
    std::vector<Footprint> result;
    for (std::vector<Cell> &cells : fixedCellSets(modules)) {
        Footprint f;
        f.key = footprintKey(cells);
        f.cells = std::move(cells);
        result.push_back(std::move(f));
    }
    std::sort(result.begin(), result.end(), [](const Footprint &a, const Footprint &b) {
        return a.key != b.key ? a.key < b.key : a.cells < b.cells;
    });
    return result;
}

std::vector<Footprint> freeFootprints(int modules)
{
    std::vector<Footprint> result;
    for (const Footprint &f : fixedFootprints(modules)) {
        if (!result.empty() && result.back().key == f.key)
            continue;
        // The class's own placement: the one whose text is the key.
        Footprint free = f;
        for (SquareSymmetry s : allSquareSymmetries()) {
            std::vector<Cell> image;
            for (const Cell &c : f.cells)
                image.push_back(transformedCell(c, s));
            image = normalised(std::move(image));
            if (footprintText(image) == f.key) {
                free.cells = std::move(image);
                break;
            }
        }
        result.push_back(std::move(free));
    }
    return result;
}

void forEachShape(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry,
                  const std::function<bool(const Organism &)> &visit)
{
    if (modules < 1)
        return;
    const PlacementTable table(modules, symmetry);
    const bool closed = table.closedUnder(allowed);
    const unsigned mask = PlacementTable::maskOf(allowed);

    struct Found
    {
        std::string key;
        Placement shown;
    };
    std::vector<Found> found;
    table.forEachLeast(allowed, [&](const Placement &p) {
        // Its key is the least grid of all its images; the one visited the
        // least of those with allowed orientations (the same when the set
        // is closed under the group).
        Found entry{table.grid(p), p};
        std::string shownGrid = entry.key;
        for (std::size_t g = 1; g < table.symmetryCount(); ++g) {
            const Placement q = table.image(p, g);
            std::string grid = table.grid(q);
            if (closed || table.usesOnly(q, mask)) {
                if (grid < shownGrid) {
                    shownGrid = grid;
                    entry.shown = q;
                }
            }
            if (grid < entry.key)
                entry.key = std::move(grid);
        }
        found.push_back(std::move(entry));
        return true;
    });
    std::sort(found.begin(), found.end(), [](const Found &a, const Found &b) { return a.key < b.key; });
    for (const Found &entry : found)
        if (!visit(table.organism(entry.shown)))
            return;
}

ShapeCounts countShapes(int modules, const OrientationSet &allowed, ShapeSymmetry symmetry)
{
    ShapeCounts counts;
    counts.modules = modules;
    if (modules < 1)
        return counts;
    const PlacementTable table(modules, symmetry);
    const std::vector<Footprint> free = freeFootprints(modules);
    counts.fixedFootprints = static_cast<long long>(table.footprints().size());
    counts.freeFootprints = static_cast<long long>(free.size());
    long long perFootprint = 1;
    for (int k = 0; k < modules; ++k)
        perFootprint *= allowed.count();
    counts.placements = counts.fixedFootprints * perFootprint;
    std::vector<long long> robotsOnFixed(table.footprints().size(), 0);
    table.forEachLeast(allowed, [&](const Placement &p) {
        ++robotsOnFixed[static_cast<std::size_t>(p.footprint)];
        ++counts.robots;
        return true;
    });
    std::map<std::string, long long> robotsOf;
    for (std::size_t f = 0; f < robotsOnFixed.size(); ++f)
        robotsOf[table.footprints()[f].key] += robotsOnFixed[f];
    for (const Footprint &f : free)
        counts.perFootprint.push_back({f.key, robotsOf[f.key]});
    return counts;
}

} // namespace loco
