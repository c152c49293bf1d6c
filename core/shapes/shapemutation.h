// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shapeenumeration.h"

#include "optim/random.h"
#include "organism/organism.h"

#include <optional>

namespace loco {

// The limits every candidate keeps: a module count in [minModules,
// maxModules], the allowed orientations, one connected piece within the
// format's limits (docs/robot-format.md).
struct ShapeConstraints
{
    int minModules = 1;
    int maxModules = 5;
    OrientationSet allowed = OrientationSet::all();
};

enum class MutationKind { Add, Remove, Move, Turn };

// A random connected shape of `modules` modules: grown cell by cell from one
// module, each new cell drawn among the free side neighbours, each
// orientation drawn from the allowed ones.
Organism randomShape(int modules, const ShapeConstraints &constraints, Random &random);

// One mutation: Add docks a new module on a free side of the shape; Remove
// takes one away where the rest stays connected; Move does both (the module
// keeps its orientation); Turn gives one module another allowed orientation.
// nullopt when the kind cannot apply within the constraints (a Remove at
// minModules, an Add at maxModules, a Turn with one allowed orientation).
// Depends only on the parent and the random state.
std::optional<Organism> mutate(const Organism &parent, MutationKind kind, const ShapeConstraints &constraints,
                               Random &random);
// A kind drawn among those that can apply, then mutate; retried a bounded
// number of times, so the child may equal the parent's shape only when
// nothing else is possible.
Organism mutateAny(const Organism &parent, const ShapeConstraints &constraints, Random &random);

} // namespace loco
