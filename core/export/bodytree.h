// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/organism.h"
#include "sim/robotmodel.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace loco {

// A joint of the tree: a module's hinge or a rigid dock between two modules.
struct TreeJoint
{
    bool hinge = false;
    int moduleA = 0;            // the hinge's module, or the dock's lower module id
    int moduleB = 0;            // the same module for a hinge, the higher id for a dock
    int parentHalf = 0;         // indices into RobotModel::halves
    int childHalf = 0;
    bool moves = false;         // a hinge the simulator can turn (not locked by a loop)
    Eigen::Vector3d axis;       // for moving hinges: the child's axis relative to the parent
};

// A dock left out of the tree because it would close a loop.
struct LoopDock
{
    int moduleA = 0;            // lower module id
    int moduleB = 0;
    int halfA = 0;              // the two halves it ties
    int halfB = 0;
};

// A moving hinge left out of a docks-first tree because it would close a
// loop: its two halves are already joined through the tree.
struct LoopHinge
{
    int moduleId = 0;
    int halfA = 0;              // body half
    int halfB = 0;              // head half
    // The tree joint on the same line (parallel axis through the anchor)
    // between the same two rigid parts, when there is one: this hinge then
    // is that joint, turned the same way (sign 1) or the other (−1).
    int sharedWith = 0;         // module id of that joint, 0 for none
    double sign = 1;
};

// Which edges a loop leaves out of the tree.
enum class TreeOrder
{
    HingesFirst, // every hinge is a joint; docks that close a loop are left out (URDF)
    DocksFirst,  // rigid parts first: hinges that close a loop are left out (MJCF)
};

// The organism's module halves as the kinematic tree the URDF and the MJCF
// export write (docs/export.md): every hinge, then the docks in module
// order, minus the docks that would close a loop (HingesFirst); or the
// docks first, minus the hinges that would close a loop (DocksFirst: every
// rigid part of the simulator is then a rigid subtree, and only hinges
// close loops); oriented breadth first from module 1's body half. Every
// half's frame sits at the joint that carries it, axis aligned with the
// world at the start pose.
struct BodyTree
{
    RobotModel model;
    int root = 0;                        // module 1's body half
    std::vector<Eigen::Vector3d> frame;  // per half: its frame's world position
    std::vector<int> parent;             // per half: parent half, -1 for the root
    std::vector<TreeJoint> joints;       // parents before children
    std::vector<LoopDock> loopDocks;     // in module order (HingesFirst)
    std::vector<LoopHinge> loopHinges;   // in module order (DocksFirst)

    int lockedHinges() const;
};

BodyTree buildBodyTree(const Organism &organism, double moduleSize, TreeOrder order = TreeOrder::HingesFirst);

// "m3_body", "m3_head": the name of a half's link or body.
std::string halfName(const HalfBox &half);

// The diagonal of a solid box's inertia tensor about its centre, the
// per-half inertia the simulator sums into each rigid part.
Eigen::Vector3d boxInertia(double mass, const Eigen::Vector3d &size);

// The RGB the 3D view draws a half in: head halves a little darker.
Eigen::Vector3d halfColour(const HalfBox &half);

} // namespace loco
