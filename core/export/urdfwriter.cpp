// SPDX-License-Identifier: GPL-3.0-or-later
#include "urdfwriter.h"

#include "bodytree.h"
#include "exporttext.h"
#include "organismcomment.h"

#include <cstddef>
#include <numbers>
#include <sstream>

namespace loco {

namespace {

// The simulator's hinge stops (core/sim/odeworld.cpp, docs/simulation.md).
constexpr double kHingeRange = std::numbers::pi / 2;

void writeLink(std::ostringstream &out, const HalfBox &half, const Eigen::Vector3d &frame, double mass)
{
    const std::string origin = "<origin xyz=\"" + vectorText(half.centre - frame) + "\" rpy=\"0 0 0\"/>";
    const std::string box = "<geometry><box size=\"" + vectorText(half.size) + "\"/></geometry>";
    const std::string name = halfName(half);
    const Eigen::Vector3d inertia = boxInertia(mass, half.size);
    out << "  <link name=\"" << name << "\">\n"
        << "    <inertial>\n      " << origin << "\n"
        << "      <mass value=\"" << roundTripNumber(mass) << "\"/>\n"
        << "      <inertia ixx=\"" << roundTripNumber(inertia.x()) << "\" ixy=\"0\" ixz=\"0\" iyy=\""
        << roundTripNumber(inertia.y()) << "\" iyz=\"0\" izz=\"" << roundTripNumber(inertia.z()) << "\"/>\n"
        << "    </inertial>\n"
        << "    <visual>\n      " << origin << "\n      " << box << "\n"
        << "      <material name=\"" << name << "_colour\"/>\n"
        << "    </visual>\n"
        << "    <collision>\n      " << origin << "\n      " << box << "\n    </collision>\n"
        << "  </link>\n";
}

} // namespace

std::string organismToUrdf(const Organism &organism, const SimConfig &config)
{
    const BodyTree tree = buildBodyTree(organism, config.moduleSize);
    const RobotModel &model = tree.model;
    auto frameOf = [&](int half) { return tree.frame[static_cast<std::size_t>(half)]; };

    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!--\n"
        << organismComment(organism, "URDF", config)
        << "  Links: base_link (no mass: the grid origin on the ground, for ROS tools whose root may\n"
        << "  not have inertia), then m<i>_body and m<i>_head per module i. Joint m<i>_hinge is module\n"
        << "  i's hinge: a positive angle lifts (pitch) or turns counter-clockwise (yaw) its head half,\n"
        << "  whichever half is the URDF parent. dock_<a>_<b> are rigid docks of modules a and b.\n"
        << "  The <mujoco> element keeps every link a body in MuJoCo, which ROS tools ignore; the\n"
        << "  robot is fixed to MuJoCo's world there: `loco export mjcf` writes one that walks.\n";
    if (tree.lockedHinges() > 0)
        out << "  Hinges whose two halves a docking loop ties together cannot move in the simulator;\n"
            << "  they are fixed joints here.\n";
    if (tree.loopDocks.empty()) {
        out << "  The dock graph is a tree: every dock is a joint.\n";
    } else {
        out << "  URDF is a tree: these loop-closing docks are omitted (the simulator keeps them rigid):";
        for (std::size_t i = 0; i < tree.loopDocks.size(); ++i)
            out << (i % 8 == 0 ? "\n    " : " ") << "dock_" << tree.loopDocks[i].moduleA << '_'
                << tree.loopDocks[i].moduleB;
        out << "\n";
    }
    out << "-->\n<robot name=\"" << xmlEscape(organism.name()) << "\">\n";
    // MuJoCo's URDF defaults fuse every link without a moving joint into its
    // parent, and the links fixed to base_link into the world, whose mass
    // mjModel then drops; keep each link a body, with its colours.
    out << "  <mujoco><compiler fusestatic=\"false\" discardvisual=\"false\"/></mujoco>\n";

    for (const HalfBox &half : model.halves) {
        out << "  <material name=\"" << halfName(half) << "_colour\"><color rgba=\"" << vectorText(halfColour(half))
            << " 1\"/></material>\n";
    }
    out << "  <link name=\"base_link\"/>\n";
    const double halfMass = config.moduleMass / 2;
    for (std::size_t h = 0; h < model.halves.size(); ++h)
        writeLink(out, model.halves[h], tree.frame[h], halfMass);

    out << "  <joint name=\"base_joint\" type=\"fixed\">\n"
        << "    <parent link=\"base_link\"/>\n    <child link=\""
        << halfName(model.halves[static_cast<std::size_t>(tree.root)]) << "\"/>\n    <origin xyz=\""
        << vectorText(frameOf(tree.root)) << "\" rpy=\"0 0 0\"/>\n"
        << "  </joint>\n";
    for (const TreeJoint &j : tree.joints) {
        const std::string name = j.hinge ? "m" + std::to_string(j.moduleA) + "_hinge"
                                         : "dock_" + std::to_string(j.moduleA) + "_" + std::to_string(j.moduleB);
        out << "  <joint name=\"" << name << "\" type=\"" << (j.moves ? "revolute" : "fixed") << "\">\n"
            << "    <parent link=\"" << halfName(model.halves[static_cast<std::size_t>(j.parentHalf)])
            << "\"/>\n    <child link=\"" << halfName(model.halves[static_cast<std::size_t>(j.childHalf)]) << "\"/>\n"
            << "    <origin xyz=\"" << vectorText(frameOf(j.childHalf) - frameOf(j.parentHalf)) << "\" rpy=\"0 0 0\"/>\n";
        if (j.moves) {
            out << "    <axis xyz=\"" << vectorText(j.axis) << "\"/>\n"
                << "    <limit lower=\"" << roundTripNumber(-kHingeRange) << "\" upper=\""
                << roundTripNumber(kHingeRange) << "\" effort=\"" << roundTripNumber(config.torqueLimit)
                << "\" velocity=\"" << roundTripNumber(config.maxJointSpeed) << "\"/>\n";
        }
        out << "  </joint>\n";
    }
    out << "</robot>\n";
    return out.str();
}

} // namespace loco
