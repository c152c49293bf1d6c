// SPDX-License-Identifier: GPL-3.0-or-later
#include "placementtable.h"

#include "contract.h"

#include <algorithm>
#include <climits>
#include <map>

namespace loco {

namespace {

using Cell = std::pair<int, int>;

int digitAt(std::uint64_t digits, int cell)
{
    return static_cast<int>((digits >> (3 * cell)) & 7u);
}

} // namespace

int orientationDigit(Orientation o)
{
    return (o.kind == HingeKind::Yaw ? 4 : 0) + static_cast<int>(o.head);
}

Orientation orientationOfDigit(int digit)
{
    return {kAllDirections[static_cast<std::size_t>(digit % 4)], digit < 4 ? HingeKind::Pitch : HingeKind::Yaw};
}

PlacementTable::PlacementTable(int modules, ShapeSymmetry symmetry)
    : m_modules(modules), m_symmetries(symmetriesOf(symmetry).begin(), symmetriesOf(symmetry).end()),
      m_orientationImage(m_symmetries.size())
{
    if (modules > kMaxEnumeratedModules)
        contractViolation("shape enumeration: too many modules to enumerate");
    // forEachLeast skips image 0 as the placement itself.
    if (m_symmetries.front() != SquareSymmetry::Identity)
        contractViolation("shape enumeration: a symmetry group must start with the identity");
    m_footprints = fixedFootprints(modules);
    std::map<std::vector<Cell>, int> indexOf;
    for (std::size_t i = 0; i < m_footprints.size(); ++i)
        indexOf.emplace(m_footprints[i].cells, static_cast<int>(i));
    for (const Footprint &f : m_footprints) {
        GridTemplate t;
        t.text = footprintText(f.cells);
        // Cells are in reading order, and so are the '#'s of the text.
        for (std::size_t i = 0; i < t.text.size(); ++i)
            if (t.text[i] == '#')
                t.offsets.push_back(i);
        m_templates.push_back(std::move(t));
    }
    for (std::size_t g = 0; g < m_symmetries.size(); ++g) {
        for (int d = 0; d < 8; ++d)
            m_orientationImage[g][static_cast<std::size_t>(d)] =
                orientationDigit(transformed(orientationOfDigit(d), m_symmetries[g]));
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
            const auto found = indexOf.find(sorted);
            if (found == indexOf.end())
                contractViolation("shape enumeration: a symmetry left the fixed footprints");
            Image image;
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

Placement PlacementTable::image(const Placement &p, std::size_t symmetry) const
{
    const Image &image = m_images[symmetry][static_cast<std::size_t>(p.footprint)];
    const std::array<int, 8> &map = m_orientationImage[symmetry];
    std::uint64_t digits = 0;
    for (int k = 0; k < m_modules; ++k)
        digits |= static_cast<std::uint64_t>(map[static_cast<std::size_t>(digitAt(p.digits, k))])
                  << image.shift[static_cast<std::size_t>(k)];
    return {image.target, digits};
}

std::string PlacementTable::grid(const Placement &p) const
{
    const GridTemplate &t = m_templates[static_cast<std::size_t>(p.footprint)];
    std::string text = t.text;
    for (int k = 0; k < m_modules; ++k)
        text[t.offsets[static_cast<std::size_t>(k)]] = orientationChar(orientationOfDigit(digitAt(p.digits, k)));
    return text;
}

Organism PlacementTable::organism(const Placement &p) const
{
    const Footprint &f = m_footprints[static_cast<std::size_t>(p.footprint)];
    std::vector<Module> modules;
    for (int k = 0; k < m_modules; ++k) {
        Module m;
        m.row = f.cells[static_cast<std::size_t>(k)].first;
        m.col = f.cells[static_cast<std::size_t>(k)].second;
        m.orientation = orientationOfDigit(digitAt(p.digits, k));
        modules.push_back(m);
    }
    return Organism("shape", {}, std::move(modules));
}

bool PlacementTable::closedUnder(const OrientationSet &allowed) const
{
    for (const std::array<int, 8> &map : m_orientationImage)
        for (int d = 0; d < 8; ++d)
            if (allowed.allows(orientationOfDigit(d))
                && !allowed.allows(orientationOfDigit(map[static_cast<std::size_t>(d)])))
                return false;
    return true;
}

unsigned PlacementTable::maskOf(const OrientationSet &allowed)
{
    unsigned mask = 0;
    for (Orientation o : allowed.orientations())
        mask |= 1u << orientationDigit(o);
    return mask;
}

bool PlacementTable::usesOnly(const Placement &p, unsigned mask) const
{
    for (int k = 0; k < m_modules; ++k)
        if (!(mask & (1u << digitAt(p.digits, k))))
            return false;
    return true;
}

void PlacementTable::forEachLeast(const OrientationSet &allowed,
                                  const std::function<bool(const Placement &)> &found) const
{
    const std::vector<Orientation> choices = allowed.orientations();
    if (choices.empty() || m_modules < 1)
        return;
    std::vector<std::uint64_t> digitOf;
    for (Orientation o : choices)
        digitOf.push_back(static_cast<std::uint64_t>(orientationDigit(o)));
    const unsigned mask = maskOf(allowed);
    const bool closed = closedUnder(allowed);
    const std::size_t count = choices.size();
    const auto cells = static_cast<std::size_t>(m_modules);
    for (std::size_t f = 0; f < m_footprints.size(); ++f) {
        std::vector<std::size_t> odometer(cells, 0);
        for (;;) {
            Placement p{static_cast<int>(f), 0};
            for (std::size_t k = 0; k < cells; ++k)
                p.digits |= digitOf[odometer[k]] << (3 * k);
            bool least = true;
            for (std::size_t g = 1; g < m_symmetries.size() && least; ++g) {
                const Placement q = image(p, g);
                if (q < p && (closed || usesOnly(q, mask)))
                    least = false;
            }
            if (least && !found(p))
                return;
            std::size_t k = 0;
            while (k < cells && ++odometer[k] == count)
                odometer[k++] = 0;
            if (k == cells)
                break;
        }
    }
}

} // namespace loco
