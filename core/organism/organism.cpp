// SPDX-License-Identifier: GPL-3.0-or-later
#include "organism.h"

#include <QCryptographicHash>

#include <algorithm>
#include <climits>

namespace loco {

Organism::Organism(std::string name, std::string description, std::vector<Module> modules)
    : m_name(std::move(name)), m_description(std::move(description)), m_modules(std::move(modules))
{
    std::sort(m_modules.begin(), m_modules.end(), [](const Module &a, const Module &b) {
        return a.row != b.row ? a.row < b.row : a.col < b.col;
    });
    int minRow = INT_MAX, minCol = INT_MAX;
    for (const Module &m : m_modules) {
        minRow = std::min(minRow, m.row);
        minCol = std::min(minCol, m.col);
    }
    int id = 1;
    for (Module &m : m_modules) {
        m.row -= minRow;
        m.col -= minCol;
        m.id = id++;
    }
}

int Organism::rows() const
{
    int rows = 0;
    for (const Module &m : m_modules)
        rows = std::max(rows, m.row + 1);
    return rows;
}

int Organism::columns() const
{
    int cols = 0;
    for (const Module &m : m_modules)
        cols = std::max(cols, m.col + 1);
    return cols;
}

std::optional<int> Organism::moduleAt(int row, int col) const
{
    for (const Module &m : m_modules)
        if (m.row == row && m.col == col)
            return m.id;
    return std::nullopt;
}

std::vector<Neighbor> Organism::neighbors(int id) const
{
    std::vector<Neighbor> result;
    const Module &self = module(id);
    for (Direction d : kAllDirections) {
        if (auto other = moduleAt(self.row + rowStep(d), self.col + columnStep(d)))
            result.push_back({d, *other});
    }
    return result;
}

std::string Organism::canonicalGrid() const
{
    std::string text;
    const int nRows = rows();
    const int nCols = columns();
    for (int r = 0; r < nRows; ++r) {
        std::string line(static_cast<std::size_t>(nCols), '.');
        for (const Module &m : m_modules)
            if (m.row == r)
                line[static_cast<std::size_t>(m.col)] = orientationChar(m.orientation);
        line.erase(line.find_last_not_of('.') + 1);
        text += line;
        text += '\n';
    }
    return text;
}

std::string Organism::contentHash() const
{
    const std::string canonical = "loco-grid-1\n" + canonicalGrid();
    const QByteArray digest = QCryptographicHash::hash(
        QByteArrayView(canonical.data(), static_cast<qsizetype>(canonical.size())),
        QCryptographicHash::Sha256);
    return digest.toHex().toStdString();
}

bool Organism::sameShape(const Organism &other) const
{
    return canonicalGrid() == other.canonicalGrid();
}

} // namespace loco
