#include "urdfwriter.h"

#include "exporttext.h"
#include "render/modulecolors.h"
#include "sim/robotmodel.h"

#include <Eigen/Core>

#include <cstddef>
#include <numbers>
#include <numeric>
#include <queue>
#include <sstream>

namespace loco {

namespace {

// The simulator's hinge stops (core/sim/odeworld.cpp, docs/simulation.md).
constexpr double kHingeRange = std::numbers::pi / 2;
// Head halves a little darker than bodies, as in the 3D view.
constexpr double kHeadShade = 0.8;

struct Edge
{
    int a = 0;          // half index
    int b = 0;
    int moduleA = 0;    // for docks: the two modules; for hinges both the module
    int moduleB = 0;
    bool hinge = false;
    Eigen::Vector3d anchor; // world point the child's link frame sits at
};

std::string xmlEscape(std::string_view text)
{
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string vec(const Eigen::Vector3d &v)
{
    return roundTripNumber(v.x() + 0.0) + ' ' + roundTripNumber(v.y() + 0.0) + ' ' + roundTripNumber(v.z() + 0.0);
}

std::string linkName(const HalfBox &half)
{
    return "m" + std::to_string(half.moduleId) + (half.head ? "_head" : "_body");
}

int halfIndex(int moduleId, bool head)
{
    return 2 * (moduleId - 1) + (head ? 1 : 0);
}

int findRoot(std::vector<int> &parent, int i)
{
    while (parent[static_cast<std::size_t>(i)] != i)
        i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
}

// Every hinge, then every dock in module order: hinges are a matching of
// the halves, so they never close a loop and all of them make the tree;
// only docks can be left out.
std::vector<Edge> allEdges(const Organism &organism, const RobotModel &model)
{
    std::vector<Edge> edges;
    for (const HingeSpec &hinge : model.hinges)
        edges.push_back({halfIndex(hinge.moduleId, false), halfIndex(hinge.moduleId, true), hinge.moduleId,
                         hinge.moduleId, true, hinge.anchor});
    for (const Module &mod : organism.modules()) {
        for (const Neighbor &n : organism.neighbors(mod.id)) {
            if (n.moduleId < mod.id)
                continue;
            const Module &other = organism.module(n.moduleId);
            const bool mine = mod.orientation.head == n.side;
            const bool theirs = other.orientation.head == opposite(n.side);
            // The docking faces meet halfway between the two module centres.
            const Eigen::Vector3d anchor = (model.hinges[static_cast<std::size_t>(mod.id - 1)].anchor
                                            + model.hinges[static_cast<std::size_t>(other.id - 1)].anchor)
                / 2;
            edges.push_back({halfIndex(mod.id, mine), halfIndex(other.id, theirs), mod.id, other.id, false, anchor});
        }
    }
    return edges;
}

void writeLink(std::ostringstream &out, const HalfBox &half, const Eigen::Vector3d &frame, double mass)
{
    const Eigen::Vector3d &s = half.size;
    const Eigen::Vector3d offset = half.centre - frame;
    const std::string origin = "<origin xyz=\"" + vec(offset) + "\" rpy=\"0 0 0\"/>";
    const std::string box = "<geometry><box size=\"" + vec(s) + "\"/></geometry>";
    const std::string name = linkName(half);
    out << "  <link name=\"" << name << "\">\n"
        << "    <inertial>\n      " << origin << "\n"
        << "      <mass value=\"" << roundTripNumber(mass) << "\"/>\n"
        // A solid box about its centre; the simulator sums these per rigid part.
        << "      <inertia ixx=\"" << roundTripNumber(mass / 12 * (s.y() * s.y() + s.z() * s.z()))
        << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << roundTripNumber(mass / 12 * (s.x() * s.x() + s.z() * s.z()))
        << "\" iyz=\"0\" izz=\"" << roundTripNumber(mass / 12 * (s.x() * s.x() + s.y() * s.y())) << "\"/>\n"
        << "    </inertial>\n"
        << "    <visual>\n      " << origin << "\n      " << box << "\n"
        << "      <material name=\"m" << half.moduleId << (half.head ? "_head" : "_body") << "_colour\"/>\n"
        << "    </visual>\n"
        << "    <collision>\n      " << origin << "\n      " << box << "\n    </collision>\n"
        << "  </link>\n";
}

} // namespace

std::string organismToUrdf(const Organism &organism, const SimConfig &config)
{
    const RobotModel model = buildRobotModel(organism, config.moduleSize);
    const int halves = static_cast<int>(model.halves.size());
    const std::vector<Edge> edges = allEdges(organism, model);

    std::vector<int> parent(static_cast<std::size_t>(halves));
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<std::vector<std::size_t>> adjacent(static_cast<std::size_t>(halves));
    std::vector<const Edge *> omitted;
    for (const Edge &e : edges) {
        const int ra = findRoot(parent, e.a), rb = findRoot(parent, e.b);
        if (ra == rb) {
            omitted.push_back(&e);
            continue;
        }
        parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
        const auto index = static_cast<std::size_t>(&e - edges.data());
        adjacent[static_cast<std::size_t>(e.a)].push_back(index);
        adjacent[static_cast<std::size_t>(e.b)].push_back(index);
    }

    // Orient the tree from the root half (module 1's body half, which carries
    // the module's centre) breadth first; every link's frame sits at the
    // joint that carries it, axis aligned with the world at the start pose.
    std::vector<Eigen::Vector3d> frame(static_cast<std::size_t>(halves), Eigen::Vector3d::Zero());
    std::vector<bool> seen(static_cast<std::size_t>(halves), false);
    struct TreeJoint
    {
        const Edge *edge;
        int parentHalf;
        int childHalf;
    };
    std::vector<TreeJoint> joints;
    const int root = halfIndex(1, false);
    frame[static_cast<std::size_t>(root)] = model.hinges.front().anchor;
    seen[static_cast<std::size_t>(root)] = true;
    std::queue<int> queue;
    queue.push(root);
    while (!queue.empty()) {
        const int h = queue.front();
        queue.pop();
        for (std::size_t index : adjacent[static_cast<std::size_t>(h)]) {
            const Edge &e = edges[index];
            const int child = e.a == h ? e.b : e.a;
            if (seen[static_cast<std::size_t>(child)])
                continue;
            seen[static_cast<std::size_t>(child)] = true;
            frame[static_cast<std::size_t>(child)] = e.anchor;
            joints.push_back({&e, h, child});
            queue.push(child);
        }
    }

    const double halfMass = config.moduleMass / 2;
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!--\n"
        << "  LocoStudio organism \"" << commentSafe(organism.name()) << "\" as URDF (docs/export.md).\n"
        << "  Made by loco " << LOCO_VERSION << " from the organism with content hash\n  "
        << organism.contentHash() << ",\n"
        << "  " << organism.moduleCount() << " modules, grid (one row per line):\n";
    std::istringstream grid(organism.canonicalGrid());
    for (std::string line; std::getline(grid, line);)
        out << "    " << commentSafe(line) << "\n";
    out << "  Model (SimConfig): module edge " << roundTripNumber(config.moduleSize) << " m, module mass "
        << roundTripNumber(config.moduleMass) << " kg (two halves of " << roundTripNumber(halfMass)
        << " kg), hinge range +-pi/2,\n"
        << "  effort " << roundTripNumber(config.torqueLimit) << " N m, velocity "
        << roundTripNumber(config.maxJointSpeed) << " rad/s. Start pose: every hinge at 0, box bottoms on z = 0.\n"
        << "  Links: base_link (no mass: the grid origin on the ground, for ROS tools whose root may\n"
        << "  not have inertia), then m<i>_body and m<i>_head per module i. Joint m<i>_hinge is module\n"
        << "  i's hinge: a positive angle lifts (pitch) or turns counter-clockwise (yaw) its head half,\n"
        << "  whichever half is the URDF parent. dock_<a>_<b> are rigid docks of modules a and b.\n";
    int lockedCount = 0;
    for (const HingeSpec &h : model.hinges)
        lockedCount += h.locked ? 1 : 0;
    if (lockedCount > 0)
        out << "  Hinges whose two halves a docking loop ties together cannot move in the simulator;\n"
            << "  they are fixed joints here.\n";
    if (omitted.empty()) {
        out << "  The dock graph is a tree: every dock is a joint.\n";
    } else {
        out << "  URDF is a tree: these loop-closing docks are omitted (the simulator keeps them rigid):";
        for (std::size_t i = 0; i < omitted.size(); ++i)
            out << (i % 8 == 0 ? "\n    " : " ") << "dock_" << omitted[i]->moduleA << '_' << omitted[i]->moduleB;
        out << "\n";
    }
    out << "-->\n<robot name=\"" << xmlEscape(organism.name()) << "\">\n";

    for (const HalfBox &half : model.halves) {
        const auto rgb = moduleRgb(half.moduleId);
        const double shade = half.head ? kHeadShade : 1.0;
        out << "  <material name=\"" << linkName(half) << "_colour\"><color rgba=\""
            << roundTripNumber(rgb[0] * shade) << ' ' << roundTripNumber(rgb[1] * shade) << ' '
            << roundTripNumber(rgb[2] * shade) << " 1\"/></material>\n";
    }
    out << "  <link name=\"base_link\"/>\n";
    for (const HalfBox &half : model.halves)
        writeLink(out, half, frame[static_cast<std::size_t>(halfIndex(half.moduleId, half.head))], halfMass);

    out << "  <joint name=\"base_joint\" type=\"fixed\">\n"
        << "    <parent link=\"base_link\"/>\n    <child link=\"" << linkName(model.halves[static_cast<std::size_t>(root)])
        << "\"/>\n    <origin xyz=\"" << vec(frame[static_cast<std::size_t>(root)]) << "\" rpy=\"0 0 0\"/>\n"
        << "  </joint>\n";
    for (const TreeJoint &j : joints) {
        const Edge &e = *j.edge;
        const HalfBox &p = model.halves[static_cast<std::size_t>(j.parentHalf)];
        const HalfBox &c = model.halves[static_cast<std::size_t>(j.childHalf)];
        const Eigen::Vector3d origin = frame[static_cast<std::size_t>(j.childHalf)] - frame[static_cast<std::size_t>(j.parentHalf)];
        const HingeSpec *hinge = e.hinge ? &model.hinges[static_cast<std::size_t>(e.moduleA - 1)] : nullptr;
        const bool moves = hinge && !hinge->locked;
        const std::string name = hinge ? "m" + std::to_string(e.moduleA) + "_hinge"
                                       : "dock_" + std::to_string(e.moduleA) + "_" + std::to_string(e.moduleB);
        out << "  <joint name=\"" << name << "\" type=\"" << (moves ? "revolute" : "fixed") << "\">\n"
            << "    <parent link=\"" << linkName(p) << "\"/>\n    <child link=\"" << linkName(c) << "\"/>\n"
            << "    <origin xyz=\"" << vec(origin) << "\" rpy=\"0 0 0\"/>\n";
        if (moves) {
            // URDF turns the child relative to the parent: when the parent is
            // the head half, the body turns the other way about the axis.
            const Eigen::Vector3d axis = p.head ? Eigen::Vector3d(-hinge->axis) : hinge->axis;
            out << "    <axis xyz=\"" << vec(axis) << "\"/>\n"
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
