// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapeenumeration.h"

#include "contract.h"
#include "organism/gridlimits.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <map>
#include <set>

namespace loco {

namespace {

using Cell = std::pair<int, int>;

// Orientation i of an OrientationSet: '>' '^' '<' 'v' are pitch east,
// north, west, south (kAllDirections order), 'E' 'N' 'W' 'S' the same yaw.
int orientationIndex(Orientation o)
{
    return (o.kind == HingeKind::Yaw ? 4 : 0) + static_cast<int>(o.head);
}

Orientation orientationAt(int index)
{
    return {kAllDirections[static_cast<std::size_t>(index % 4)], index < 4 ? HingeKind::Pitch : HingeKind::Yaw};
}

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

std::string ownText(const std::vector<Cell> &cells)
{
    int rows = 0, cols = 0;
    for (const auto &[row, col] : cells) {
        rows = std::max(rows, row + 1);
        cols = std::max(cols, col + 1);
    }
    std::string text;
    for (int r = 0; r < rows; ++r) {
        std::string line(static_cast<std::size_t>(cols), '.');
        for (const auto &[row, col] : cells)
            if (row == r)
                line[static_cast<std::size_t>(col)] = '#';
        line.erase(line.find_last_not_of('.') + 1);
        text += line + '\n';
    }
    return text;
}

// A placement is a fixed footprint with one orientation index per cell,
// packed three bits a cell in the footprint's reading order. Comparing
// (footprint, digits) is far cheaper than building and comparing grids,
// and any strict order picks one placement per class as well as another.
struct Placement
{
    int footprint = 0;
    std::uint64_t digits = 0;
    auto operator<=>(const Placement &) const = default;
};

// Every fixed footprint with where each symmetry of the group sends it.
class PlacementTable final
{
public:
    PlacementTable(int modules, ShapeSymmetry symmetry)
        : m_modules(modules), m_symmetries(symmetriesOf(symmetry).begin(), symmetriesOf(symmetry).end()),
          m_orientationImage(m_symmetries.size())
    {
        // Image 0 is the placement itself: the groups list Identity first.
        if (m_symmetries.front() != SquareSymmetry::Identity)
            contractViolation("shape enumeration: a symmetry group must start with the identity");
        m_footprints = fixedFootprints(modules);
        std::map<std::vector<Cell>, int> indexOf;
        for (std::size_t i = 0; i < m_footprints.size(); ++i)
            indexOf.emplace(m_footprints[i].cells, static_cast<int>(i));
        for (const Footprint &f : m_footprints)
            m_templates.push_back(gridTemplate(f.cells));
        for (std::size_t g = 0; g < m_symmetries.size(); ++g) {
            for (int o = 0; o < 8; ++o)
                m_orientationImage[g][static_cast<std::size_t>(o)] =
                    orientationIndex(transformed(orientationAt(o), m_symmetries[g]));
            std::vector<Image> images;
            for (const Footprint &f : m_footprints) {
                std::vector<Cell> moved;
                for (const Cell &c : f.cells)
                    moved.push_back(transformedCell(c, m_symmetries[g]));
                int minRow = INT_MAX, minCol = INT_MAX;
                for (const auto &[row, col] : moved) {
                    minRow = std::min(minRow, row);
                    minCol = std::min(minCol, col);
                }
                for (auto &[row, col] : moved) {
                    row -= minRow;
                    col -= minCol;
                }
                std::vector<Cell> sorted = moved;
                std::sort(sorted.begin(), sorted.end());
                Image image;
                const auto found = indexOf.find(sorted);
                if (found == indexOf.end())
                    contractViolation("shape enumeration: a symmetry left the fixed footprints");
                image.target = found->second;
                for (const Cell &c : moved) {
                    const auto at = std::lower_bound(sorted.begin(), sorted.end(), c) - sorted.begin();
                    image.shift.push_back(3 * static_cast<int>(at));
                }
                images.push_back(std::move(image));
            }
            m_images.push_back(std::move(images));
        }
    }

    const std::vector<Footprint> &footprints() const { return m_footprints; }
    std::size_t symmetryCount() const { return m_symmetries.size(); }

    Placement image(const Placement &p, std::size_t g) const
    {
        const Image &image = m_images[g][static_cast<std::size_t>(p.footprint)];
        const auto &map = m_orientationImage[g];
        std::uint64_t digits = 0;
        for (int k = 0; k < m_modules; ++k) {
            const auto o = static_cast<std::size_t>((p.digits >> (3 * k)) & 7u);
            digits |= static_cast<std::uint64_t>(map[o]) << image.shift[static_cast<std::size_t>(k)];
        }
        return {image.target, digits};
    }

    std::string grid(const Placement &p) const
    {
        const GridTemplate &t = m_templates[static_cast<std::size_t>(p.footprint)];
        std::string text = t.text;
        for (int k = 0; k < m_modules; ++k)
            text[t.offsets[static_cast<std::size_t>(k)]] =
                orientationChar(orientationAt(static_cast<int>((p.digits >> (3 * k)) & 7u)));
        return text;
    }

    Organism organism(const Placement &p) const
    {
        const Footprint &f = m_footprints[static_cast<std::size_t>(p.footprint)];
        std::vector<Module> modules;
        for (int k = 0; k < m_modules; ++k) {
            Module m;
            m.row = f.cells[static_cast<std::size_t>(k)].first;
            m.col = f.cells[static_cast<std::size_t>(k)].second;
            m.orientation = orientationAt(static_cast<int>((p.digits >> (3 * k)) & 7u));
            modules.push_back(m);
        }
        return Organism("shape", {}, std::move(modules));
    }

    bool closedUnder(const OrientationSet &allowed) const
    {
        for (const auto &map : m_orientationImage)
            for (int o = 0; o < 8; ++o)
                if (allowed.allows(orientationAt(o)) && !allowed.allows(orientationAt(map[static_cast<std::size_t>(o)])))
                    return false;
        return true;
    }

private:
    struct Image
    {
        int target = 0;
        std::vector<int> shift; // bit position of each cell's digit in the image
    };
    struct GridTemplate
    {
        std::string text;                 // the canonical grid with 'X' in every cell
        std::vector<std::size_t> offsets; // each cell's character, in reading order
    };

    static GridTemplate gridTemplate(const std::vector<Cell> &cells)
    {
        GridTemplate t;
        std::string text = ownText(cells);
        for (char &c : text)
            if (c == '#')
                c = 'X';
        // Cells are in reading order, and so are the 'X's of the text.
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == 'X')
                t.offsets.push_back(i);
        t.text = std::move(text);
        return t;
    }

    int m_modules;
    std::vector<SquareSymmetry> m_symmetries;
    std::vector<Footprint> m_footprints;
    std::vector<GridTemplate> m_templates;
    std::vector<std::array<int, 8>> m_orientationImage; // per symmetry: orientation index -> its image
    std::vector<std::vector<Image>> m_images;
};

bool allAllowed(std::uint64_t digits, int modules, unsigned allowedMask)
{
    for (int k = 0; k < modules; ++k)
        if (!(allowedMask & (1u << ((digits >> (3 * k)) & 7u))))
            return false;
    return true;
}

// Calls found(placement) for the one placement of every class that is
// least (by Placement order) among its images with allowed orientations.
template <typename Found>
void forEachLeastPlacement(const PlacementTable &table, int modules, const OrientationSet &allowed, Found &&found)
{
    const std::vector<Orientation> choices = allowed.orientations();
    if (choices.empty())
        return;
    std::vector<int> digitOf;
    unsigned mask = 0;
    for (Orientation o : choices) {
        digitOf.push_back(orientationIndex(o));
        mask |= 1u << orientationIndex(o);
    }
    const bool closed = table.closedUnder(allowed);
    const auto count = static_cast<int>(choices.size());
    for (std::size_t f = 0; f < table.footprints().size(); ++f) {
        std::vector<int> odometer(static_cast<std::size_t>(modules), 0);
        for (;;) {
            Placement p{static_cast<int>(f), 0};
            for (int k = 0; k < modules; ++k)
                p.digits |= static_cast<std::uint64_t>(digitOf[static_cast<std::size_t>(odometer[static_cast<std::size_t>(k)])])
                            << (3 * k);
            bool least = true;
            for (std::size_t g = 1; g < table.symmetryCount() && least; ++g) {
                const Placement q = table.image(p, g);
                if (q < p && (closed || allAllowed(q.digits, modules, mask)))
                    least = false;
            }
            if (least && !found(p))
                return;
            int k = 0;
            while (k < modules && ++odometer[static_cast<std::size_t>(k)] == count)
                odometer[static_cast<std::size_t>(k++)] = 0;
            if (k == modules)
                break;
        }
    }
}

void checkEnumerable(int modules)
{
    if (modules > kMaxEnumeratedModules)
        contractViolation("shape enumeration: too many modules to enumerate");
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
    return m_bits.test(static_cast<std::size_t>(orientationIndex(o)));
}

void OrientationSet::allow(Orientation o, bool on)
{
    m_bits.set(static_cast<std::size_t>(orientationIndex(o)), on);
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
            result.push_back(orientationAt(i));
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
            if (ownText(image) == f.key) {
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
    checkEnumerable(modules);
    if (modules < 1)
        return;
    const PlacementTable table(modules, symmetry);
    const bool closed = table.closedUnder(allowed);
    unsigned mask = 0;
    for (Orientation o : allowed.orientations())
        mask |= 1u << orientationIndex(o);

    struct Found
    {
        std::string key;
        Placement shown;
    };
    std::vector<Found> found;
    forEachLeastPlacement(table, modules, allowed, [&](const Placement &p) {
        Found entry{table.grid(p), p};
        std::string shownGrid = entry.key;
        for (std::size_t g = 1; g < table.symmetryCount(); ++g) {
            const Placement q = table.image(p, g);
            std::string grid = table.grid(q);
            if (closed || allAllowed(q.digits, modules, mask)) {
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
    checkEnumerable(modules);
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
    forEachLeastPlacement(table, modules, allowed, [&](const Placement &p) {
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
