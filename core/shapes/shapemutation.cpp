// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapemutation.h"

#include "contract.h"
#include "organism/gridlimits.h"

#include <algorithm>
#include <climits>
#include <set>

namespace loco {

namespace {

using Cell = std::pair<int, int>;

struct Box
{
    int minRow = INT_MAX, minCol = INT_MAX, maxRow = INT_MIN, maxCol = INT_MIN;
    void add(const Cell &c)
    {
        minRow = std::min(minRow, c.first);
        minCol = std::min(minCol, c.second);
        maxRow = std::max(maxRow, c.first);
        maxCol = std::max(maxCol, c.second);
    }
};

// The empty cells beside a shape where a module may dock, each once, in
// reading order (so a draw depends only on the shape), leaving out those
// that would take the shape past the format's 32 x 32 cells.
std::vector<Cell> freeSides(const std::vector<Module> &modules)
{
    std::set<Cell> occupied;
    Box box;
    for (const Module &m : modules) {
        occupied.insert({m.row, m.col});
        box.add({m.row, m.col});
    }
    std::set<Cell> sides;
    for (const Module &m : modules) {
        for (Direction d : kAllDirections) {
            const Cell c{m.row + rowStep(d), m.col + columnStep(d)};
            if (occupied.count(c))
                continue;
            Box grown = box;
            grown.add(c);
            if (grown.maxRow - grown.minRow + 1 > grid::kMaxRows || grown.maxCol - grown.minCol + 1 > grid::kMaxColumns)
                continue;
            sides.insert(c);
        }
    }
    return {sides.begin(), sides.end()};
}

bool connected(const std::vector<Module> &modules)
{
    if (modules.empty())
        return false;
    std::set<Cell> left;
    for (const Module &m : modules)
        left.insert({m.row, m.col});
    std::vector<Cell> stack{*left.begin()};
    left.erase(left.begin());
    while (!stack.empty()) {
        const Cell c = stack.back();
        stack.pop_back();
        for (Direction d : kAllDirections) {
            const auto it = left.find({c.first + rowStep(d), c.second + columnStep(d)});
            if (it != left.end()) {
                stack.push_back(*it);
                left.erase(it);
            }
        }
    }
    return left.empty();
}

std::vector<Module> without(const std::vector<Module> &modules, std::size_t index)
{
    std::vector<Module> rest = modules;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(index));
    return rest;
}

// The modules whose removal leaves one connected piece (never the last one).
std::vector<std::size_t> removable(const std::vector<Module> &modules)
{
    std::vector<std::size_t> result;
    if (modules.size() < 2)
        return result;
    for (std::size_t i = 0; i < modules.size(); ++i)
        if (connected(without(modules, i)))
            result.push_back(i);
    return result;
}

Orientation drawOrientation(const OrientationSet &allowed, Random &random)
{
    const std::vector<Orientation> choices = allowed.orientations();
    return choices[static_cast<std::size_t>(random.index(static_cast<int>(choices.size())))];
}

Module moduleAt(const Cell &c, Orientation o)
{
    Module m;
    m.row = c.first;
    m.col = c.second;
    m.orientation = o;
    return m;
}

int maxModules(const ShapeConstraints &constraints)
{
    return std::min(constraints.maxModules, grid::kMaxModules);
}

int minModules(const ShapeConstraints &constraints)
{
    return std::max(constraints.minModules, 1);
}

std::optional<Organism> addModule(const Organism &parent, const ShapeConstraints &constraints, Random &random)
{
    if (parent.moduleCount() >= maxModules(constraints) || constraints.allowed.count() == 0)
        return std::nullopt;
    const std::vector<Cell> sides = freeSides(parent.modules());
    if (sides.empty())
        return std::nullopt;
    const Cell c = sides[static_cast<std::size_t>(random.index(static_cast<int>(sides.size())))];
    std::vector<Module> modules = parent.modules();
    modules.push_back(moduleAt(c, drawOrientation(constraints.allowed, random)));
    return Organism(parent.name(), parent.description(), std::move(modules));
}

std::optional<Organism> removeModule(const Organism &parent, const ShapeConstraints &constraints, Random &random)
{
    if (parent.moduleCount() <= minModules(constraints))
        return std::nullopt;
    const std::vector<std::size_t> choices = removable(parent.modules());
    if (choices.empty())
        return std::nullopt;
    const std::size_t i = choices[static_cast<std::size_t>(random.index(static_cast<int>(choices.size())))];
    return Organism(parent.name(), parent.description(), without(parent.modules(), i));
}

std::optional<Organism> moveModule(const Organism &parent, Random &random)
{
    // Every (module, new cell) pair, drawn without replacement until one
    // gives another grid: moving an end of a straight snake to its other
    // end only shifts the snake.
    struct Move
    {
        std::size_t module;
        Cell to;
    };
    std::vector<Move> moves;
    for (std::size_t i : removable(parent.modules())) {
        const Module &m = parent.modules()[i];
        for (const Cell &c : freeSides(without(parent.modules(), i)))
            if (c != Cell{m.row, m.col})
                moves.push_back({i, c});
    }
    const std::string parentGrid = parent.canonicalGrid();
    while (!moves.empty()) {
        const auto pick = static_cast<std::size_t>(random.index(static_cast<int>(moves.size())));
        const Move move = moves[pick];
        moves.erase(moves.begin() + static_cast<std::ptrdiff_t>(pick));
        std::vector<Module> modules = without(parent.modules(), move.module);
        modules.push_back(moduleAt(move.to, parent.modules()[move.module].orientation));
        Organism child(parent.name(), parent.description(), std::move(modules));
        if (child.canonicalGrid() != parentGrid)
            return child;
    }
    return std::nullopt;
}

std::optional<Organism> turnModule(const Organism &parent, const ShapeConstraints &constraints, Random &random)
{
    if (constraints.allowed.count() < 2)
        return std::nullopt;
    std::vector<std::size_t> turnable;
    for (std::size_t i = 0; i < parent.modules().size(); ++i) {
        const Orientation own = parent.modules()[i].orientation;
        if (constraints.allowed.count() > (constraints.allowed.allows(own) ? 1 : 0))
            turnable.push_back(i);
    }
    if (turnable.empty())
        return std::nullopt;
    const std::size_t i = turnable[static_cast<std::size_t>(random.index(static_cast<int>(turnable.size())))];
    std::vector<Orientation> others;
    for (Orientation o : constraints.allowed.orientations())
        if (o != parent.modules()[i].orientation)
            others.push_back(o);
    std::vector<Module> modules = parent.modules();
    modules[i].orientation = others[static_cast<std::size_t>(random.index(static_cast<int>(others.size())))];
    return Organism(parent.name(), parent.description(), std::move(modules));
}

} // namespace

Organism randomShape(int modules, const ShapeConstraints &constraints, Random &random)
{
    if (modules < 1 || modules > grid::kMaxModules)
        contractViolation("randomShape: the module count must be within 1..64");
    if (constraints.allowed.count() == 0)
        contractViolation("randomShape: no orientation is allowed");
    std::vector<Module> grown{moduleAt({0, 0}, drawOrientation(constraints.allowed, random))};
    while (static_cast<int>(grown.size()) < modules) {
        const std::vector<Cell> sides = freeSides(grown);
        const Cell c = sides[static_cast<std::size_t>(random.index(static_cast<int>(sides.size())))];
        grown.push_back(moduleAt(c, drawOrientation(constraints.allowed, random)));
    }
    return Organism("shape", {}, std::move(grown));
}

std::optional<Organism> mutate(const Organism &parent, MutationKind kind, const ShapeConstraints &constraints,
                               Random &random)
{
    if (parent.isEmpty())
        return std::nullopt;
    switch (kind) {
    case MutationKind::Add: return addModule(parent, constraints, random);
    case MutationKind::Remove: return removeModule(parent, constraints, random);
    case MutationKind::Move: return moveModule(parent, random);
    case MutationKind::Turn: return turnModule(parent, constraints, random);
    }
    return std::nullopt;
}

Organism mutateAny(const Organism &parent, const ShapeConstraints &constraints, Random &random)
{
    // Whether a kind applies depends on the shape alone, so drawing among
    // the kinds not yet refused is drawing evenly among those that apply;
    // every child mutate() gives differs from its parent's grid.
    std::vector<MutationKind> kinds{MutationKind::Add, MutationKind::Remove, MutationKind::Move, MutationKind::Turn};
    while (!kinds.empty()) {
        const auto pick = static_cast<std::size_t>(random.index(static_cast<int>(kinds.size())));
        if (std::optional<Organism> child = mutate(parent, kinds[pick], constraints, random))
            return *std::move(child);
        kinds.erase(kinds.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    return parent;
}

} // namespace loco
