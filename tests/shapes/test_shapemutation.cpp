// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapes/shapemutation.h"

#include "organism/gridlimits.h"
#include "shapetestsupport.h"

#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

namespace loco {
namespace {

using test::isConnected;
using test::shapeFromGrid;

const MutationKind kKinds[] = {MutationKind::Add, MutationKind::Remove, MutationKind::Move, MutationKind::Turn};

// Modules of `a` found, with their orientation, in `b` shifted by (dr, dc).
int matches(const Organism &a, const Organism &b, int dr, int dc)
{
    int count = 0;
    for (const Module &m : a.modules()) {
        const std::optional<int> id = b.moduleAt(m.row + dr, m.col + dc);
        if (id && b.module(*id).orientation == m.orientation)
            ++count;
    }
    return count;
}

// The most modules of `a` that `b` holds in place under one shift (a child
// is renumbered and shifted to its own corner).
int bestOverlap(const Organism &a, const Organism &b, int *dr = nullptr, int *dc = nullptr)
{
    int best = 0;
    for (const Module &p : a.modules())
        for (const Module &q : b.modules()) {
            const int m = matches(a, b, q.row - p.row, q.col - p.col);
            if (m > best) {
                best = m;
                if (dr)
                    *dr = q.row - p.row;
                if (dc)
                    *dc = q.col - p.col;
            }
        }
    return best;
}

void expectWithin(const Organism &o, const ShapeConstraints &c)
{
    EXPECT_TRUE(isConnected(o)) << o.canonicalGrid();
    EXPECT_GE(o.moduleCount(), c.minModules);
    EXPECT_LE(o.moduleCount(), c.maxModules);
    EXPECT_LE(o.rows(), grid::kMaxRows);
    EXPECT_LE(o.columns(), grid::kMaxColumns);
    for (const Module &m : o.modules())
        EXPECT_TRUE(c.allowed.allows(m.orientation)) << o.canonicalGrid();
}

// Checks that the child is what its kind says of the parent.
void expectKind(const Organism &parent, const Organism &child, MutationKind kind, const ShapeConstraints &c)
{
    const int n = parent.moduleCount();
    SCOPED_TRACE(parent.canonicalGrid() + " -> " + child.canonicalGrid());
    EXPECT_NE(child.canonicalGrid(), parent.canonicalGrid());
    switch (kind) {
    case MutationKind::Add:
        ASSERT_EQ(child.moduleCount(), n + 1);
        EXPECT_EQ(bestOverlap(parent, child), n);
        break;
    case MutationKind::Remove:
        ASSERT_EQ(child.moduleCount(), n - 1);
        EXPECT_EQ(bestOverlap(child, parent), n - 1);
        break;
    case MutationKind::Move: {
        ASSERT_EQ(child.moduleCount(), n);
        // All but one module stay; the one that went keeps its orientation.
        bool found = false;
        for (const Module &p : parent.modules())
            for (const Module &q : child.modules()) {
                const int dr = q.row - p.row, dc = q.col - p.col;
                if (matches(parent, child, dr, dc) != n - 1)
                    continue;
                std::multiset<char> gone, come;
                for (const Module &m : parent.modules()) {
                    const std::optional<int> id = child.moduleAt(m.row + dr, m.col + dc);
                    if (!id || child.module(*id).orientation != m.orientation)
                        gone.insert(orientationChar(m.orientation));
                }
                for (const Module &m : child.modules()) {
                    const std::optional<int> id = parent.moduleAt(m.row - dr, m.col - dc);
                    if (!id || parent.module(*id).orientation != m.orientation)
                        come.insert(orientationChar(m.orientation));
                }
                found = found || gone == come;
            }
        EXPECT_TRUE(found);
        break;
    }
    case MutationKind::Turn: {
        ASSERT_EQ(child.moduleCount(), n);
        int turned = 0;
        for (const Module &m : parent.modules()) {
            const std::optional<int> id = child.moduleAt(m.row, m.col);
            ASSERT_TRUE(id.has_value());
            if (child.module(*id).orientation != m.orientation) {
                ++turned;
                EXPECT_TRUE(c.allowed.allows(child.module(*id).orientation));
            }
        }
        EXPECT_EQ(turned, 1);
        break;
    }
    }
}

TEST(ShapeMutation, RandomShapesKeepTheConstraintsAndFollowTheSeed)
{
    ShapeConstraints c;
    c.minModules = 1;
    c.maxModules = 12;
    c.allowed = *OrientationSet::parse("><E");
    std::set<std::string> grids;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const int n = 1 + static_cast<int>(seed % 12);
        Random a(seed), b(seed);
        const Organism shape = randomShape(n, c, a);
        EXPECT_EQ(shape.moduleCount(), n);
        expectWithin(shape, c);
        EXPECT_EQ(randomShape(n, c, b).canonicalGrid(), shape.canonicalGrid());
        grids.insert(shape.canonicalGrid());
    }
    EXPECT_GT(grids.size(), 30u);
}

TEST(ShapeMutation, EveryKindDoesWhatItSaysWithinTheConstraints)
{
    ShapeConstraints c;
    c.minModules = 2;
    c.maxModules = 7;
    c.allowed = OrientationSet::pitchOnly();
    Random random(7);
    int applied[4] = {0, 0, 0, 0};
    for (int trial = 0; trial < 300; ++trial) {
        const Organism parent = randomShape(2 + random.index(6), c, random);
        for (int k = 0; k < 4; ++k) {
            const std::optional<Organism> child = mutate(parent, kKinds[k], c, random);
            if (!child)
                continue;
            ++applied[k];
            expectWithin(*child, c);
            expectKind(parent, *child, kKinds[k], c);
            EXPECT_EQ(child->name(), parent.name());
        }
    }
    for (int k = 0; k < 4; ++k)
        EXPECT_GT(applied[k], 150) << k;
}

TEST(ShapeMutation, RemoveNeverSplitsTheShape)
{
    // Only an end of a row, or a tip of the cross, can go.
    ShapeConstraints c;
    c.minModules = 1;
    c.maxModules = 9;
    const Organism row = shapeFromGrid(">>>\n");
    const Organism cross = shapeFromGrid(".^.\n>>>\n.v.\n");
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        Random random(seed);
        EXPECT_EQ(mutate(row, MutationKind::Remove, c, random)->canonicalGrid(), ">>\n");
        const Organism tipless = *mutate(cross, MutationKind::Remove, c, random);
        EXPECT_TRUE(isConnected(tipless));
        EXPECT_EQ(footprintKey(tipless), footprintKey(shapeFromGrid(">>>\n.>.\n"))) << tipless.canonicalGrid();
    }
}

TEST(ShapeMutation, KindsThatCannotApplyGiveNothing)
{
    Random random(3);
    ShapeConstraints c;
    c.minModules = 3;
    c.maxModules = 3;
    c.allowed = *OrientationSet::parse(">");
    const Organism row = shapeFromGrid(">>>\n");
    EXPECT_FALSE(mutate(row, MutationKind::Add, c, random).has_value());
    EXPECT_FALSE(mutate(row, MutationKind::Remove, c, random).has_value());
    EXPECT_FALSE(mutate(row, MutationKind::Turn, c, random).has_value());
    EXPECT_TRUE(mutate(row, MutationKind::Move, c, random).has_value());
    c.minModules = c.maxModules = 1;
    EXPECT_FALSE(mutate(shapeFromGrid(">\n"), MutationKind::Move, c, random).has_value());
    // Nothing applies: the parent comes back.
    EXPECT_EQ(mutateAny(shapeFromGrid(">\n"), c, random).canonicalGrid(), ">\n");
    // Only a turn applies, and it turns.
    c.allowed = OrientationSet::all();
    EXPECT_NE(mutateAny(shapeFromGrid(">\n"), c, random).canonicalGrid(), ">\n");
    EXPECT_FALSE(mutate(Organism(), MutationKind::Add, c, random).has_value());
}

TEST(ShapeMutation, AddStaysWithinTheGridLimits)
{
    // A row of 32 is as wide as a grid may be: new modules go above or below.
    ShapeConstraints c;
    c.maxModules = 64;
    const Organism row = shapeFromGrid(std::string(32, '>') + "\n");
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Random random(seed);
        const Organism child = *mutate(row, MutationKind::Add, c, random);
        EXPECT_EQ(child.columns(), 32);
        EXPECT_EQ(child.rows(), 2);
    }
}

TEST(ShapeMutation, ChildrenDependOnlyOnParentAndSeed)
{
    ShapeConstraints c;
    c.minModules = 3;
    c.maxModules = 8;
    auto chain = [&](std::uint64_t seed) {
        Random random(seed);
        Organism shape = randomShape(5, c, random);
        std::vector<std::string> grids;
        for (int step = 0; step < 60; ++step) {
            const Organism child = mutateAny(shape, c, random);
            expectWithin(child, c);
            EXPECT_NE(child.canonicalGrid(), shape.canonicalGrid());
            grids.push_back(child.canonicalGrid());
            shape = child;
        }
        return grids;
    };
    EXPECT_EQ(chain(11), chain(11));
    EXPECT_NE(chain(11), chain(12));
}

} // namespace
} // namespace loco
