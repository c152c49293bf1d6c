// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "orientation.h"

#include <optional>
#include <string>
#include <vector>

namespace loco {

// One cube module in its grid cell. Rows and columns count from the top-left
// corner of the organism's bounding box; ids are 1..m in reading order.
struct Module
{
    int id = 0;
    int row = 0;
    int col = 0;
    Orientation orientation;
    int sourceLine = 0;   // where the module was read from, for messages
    int sourceColumn = 0;
};

struct Neighbor
{
    Direction side;  // which side face of this module
    int moduleId;
};

// A robot made of cube modules, docked wherever two cells share a side.
class Organism final
{
public:
    Organism() = default;
    // Modules may be given in any order and position; they are renumbered in
    // reading order and shifted so the bounding box starts at row 0, col 0.
    Organism(std::string name, std::string description, std::vector<Module> modules);

    const std::string &name() const { return m_name; }
    const std::string &description() const { return m_description; }
    void setName(std::string name) { m_name = std::move(name); }
    void setDescription(std::string text) { m_description = std::move(text); }

    const std::vector<Module> &modules() const { return m_modules; }
    int moduleCount() const { return static_cast<int>(m_modules.size()); }
    bool isEmpty() const { return m_modules.empty(); }
    const Module &module(int id) const { return m_modules.at(static_cast<std::size_t>(id - 1)); }

    int rows() const;    // bounding-box height in cells
    int columns() const; // bounding-box width in cells
    std::optional<int> moduleAt(int row, int col) const;
    // Docked neighbours in the order East, North, West, South.
    std::vector<Neighbor> neighbors(int id) const;

    // Modules and orientations only: a name, comment or description edit
    // leaves it unchanged. One line per row, '.' for empty cells.
    std::string canonicalGrid() const;
    // SHA-256 of the canonical grid, lower-case hex; gaits refer to it.
    std::string contentHash() const;

    // Same modules in the same places (ignores name, description, sources).
    bool sameShape(const Organism &other) const;

private:
    std::string m_name;
    std::string m_description;
    std::vector<Module> m_modules;
};

} // namespace loco
