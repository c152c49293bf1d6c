// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "organism/organism.h"

#include <Eigen/Core>

#include <vector>

namespace loco {

// The rigid-body layout of an organism, before any physics: every module is
// two half-boxes on one hinge, and every group of rigidly docked halves
// becomes one rigid part (one ODE body). A 5-module snake is 6 parts and 5
// hinges, with no fixed joints.
struct HalfBox
{
    int moduleId = 0;
    bool head = false;
    int part = 0;               // index into RobotModel::parts
    Eigen::Vector3d centre;     // world position at the start pose
    Eigen::Vector3d size;       // full edge lengths, axis aligned at the start pose
};

// A collision box of a part: halves that together form one box are merged
// (a docked head and body half make one 10 cm cube), so fewer geoms touch the
// ground and fewer contact rows reach the solver.
struct CollisionBox
{
    int part = 0;
    Eigen::Vector3d centre;
    Eigen::Vector3d size;
    std::vector<int> modules;   // module ids whose halves the box covers
};

struct RigidPart
{
    std::vector<int> halves;    // indices into RobotModel::halves
};

struct HingeSpec
{
    int moduleId = 0;
    int bodyPart = 0;           // part holding the module's body half
    int headPart = 0;           // part holding the head half
    Eigen::Vector3d anchor;     // module centre at the start pose
    Eigen::Vector3d axis;       // positive angle lifts / turns the head (docs/robot-format.md)
    bool locked = false;        // both halves in one part (a closed loop): cannot move
};

struct RobotModel
{
    std::vector<HalfBox> halves;  // module i's body half is 2(i-1), head half 2(i-1)+1
    std::vector<RigidPart> parts;
    std::vector<CollisionBox> boxes;
    std::vector<HingeSpec> hinges; // index moduleId - 1
    // docked[a][b]: modules a and b (1-based) share a side face
    std::vector<std::vector<bool>> docked;

    int moduleCount() const { return static_cast<int>(hinges.size()); }
};

// Start pose: flat on the ground (z = size/2), every hinge at 0, module
// (row, col) centred at x = size·col, y = −size·row.
RobotModel buildRobotModel(const Organism &organism, double moduleSize);

} // namespace loco
