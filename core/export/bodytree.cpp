// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodytree.h"

#include "render/modulecolors.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <queue>

namespace loco {

namespace {

// Head halves a little darker than bodies, as in the 3D view.
constexpr double kHeadShade = 0.8;

struct Edge
{
    int a = 0;          // half index
    int b = 0;
    int moduleA = 0;    // for docks: the two modules; for hinges both the module
    int moduleB = 0;
    bool hinge = false;
    Eigen::Vector3d anchor; // world point the child's frame sits at
};

std::size_t at(int i)
{
    return static_cast<std::size_t>(i);
}

int halfIndex(int moduleId, bool head)
{
    return 2 * (moduleId - 1) + (head ? 1 : 0);
}

int findRoot(std::vector<int> &parent, int i)
{
    while (parent[at(i)] != i)
        i = parent[at(i)] = parent[at(parent[at(i)])];
    return i;
}

// Every hinge, then every dock in module order: hinges are a matching of
// the halves, so they never close a loop and all of them make the tree;
// only docks can be left out. DocksFirst the other way round.
std::vector<Edge> allEdges(const Organism &organism, const RobotModel &model, TreeOrder order)
{
    std::vector<Edge> edges;
    std::vector<Edge> hinges;
    for (const HingeSpec &hinge : model.hinges)
        hinges.push_back({halfIndex(hinge.moduleId, false), halfIndex(hinge.moduleId, true), hinge.moduleId,
                          hinge.moduleId, true, hinge.anchor});
    if (order == TreeOrder::HingesFirst)
        edges = hinges;
    for (const Module &mod : organism.modules()) {
        for (const Neighbor &n : organism.neighbors(mod.id)) {
            if (n.moduleId < mod.id)
                continue;
            const Module &other = organism.module(n.moduleId);
            const bool mine = mod.orientation.head == n.side;
            const bool theirs = other.orientation.head == opposite(n.side);
            // The docking faces meet halfway between the two module centres.
            const Eigen::Vector3d anchor = (model.hinges[at(mod.id - 1)].anchor + model.hinges[at(other.id - 1)].anchor) / 2;
            edges.push_back({halfIndex(mod.id, mine), halfIndex(other.id, theirs), mod.id, other.id, false, anchor});
        }
    }
    if (order == TreeOrder::DocksFirst)
        edges.insert(edges.end(), hinges.begin(), hinges.end());
    return edges;
}

// Whether two hinges turn about one line: parallel axes, and the anchor of
// one on the other's axis.
bool sameLine(const HingeSpec &a, const HingeSpec &b, double moduleSize)
{
    const double tolerance = 1e-9 * moduleSize;
    if (a.axis.cross(b.axis).norm() > 1e-9)
        return false;
    const Eigen::Vector3d offset = b.anchor - a.anchor;
    return offset.cross(a.axis).norm() <= tolerance;
}

} // namespace

int BodyTree::lockedHinges() const
{
    return static_cast<int>(std::count_if(model.hinges.begin(), model.hinges.end(),
                                          [](const HingeSpec &h) { return h.locked; }));
}

BodyTree buildBodyTree(const Organism &organism, double moduleSize, TreeOrder order)
{
    BodyTree tree;
    tree.model = buildRobotModel(organism, moduleSize);
    const RobotModel &model = tree.model;
    const int halves = static_cast<int>(model.halves.size());
    const std::vector<Edge> edges = allEdges(organism, model, order);
    std::vector<int> treeHinges; // module ids of the hinges in the tree, DocksFirst

    std::vector<int> component(at(halves));
    std::iota(component.begin(), component.end(), 0);
    std::vector<std::vector<std::size_t>> adjacent(at(halves));
    for (std::size_t index = 0; index < edges.size(); ++index) {
        const Edge &e = edges[index];
        const int ra = findRoot(component, e.a), rb = findRoot(component, e.b);
        if (ra == rb) {
            if (!e.hinge) {
                // DocksFirst, a dock closes a loop of docks only: a rigid
                // part already, nothing to tie.
                if (order == TreeOrder::HingesFirst)
                    tree.loopDocks.push_back({e.moduleA, e.moduleB, e.a, e.b});
                continue;
            }
            const HingeSpec &hinge = model.hinges[at(e.moduleA - 1)];
            if (hinge.locked)
                continue; // both halves in one rigid part: it cannot move
            LoopHinge loop{e.moduleA, e.a, e.b, 0, 1};
            for (int other : treeHinges) {
                const HingeSpec &h = model.hinges[at(other - 1)];
                const bool sameParts = (h.bodyPart == hinge.bodyPart && h.headPart == hinge.headPart)
                                       || (h.bodyPart == hinge.headPart && h.headPart == hinge.bodyPart);
                if (!h.locked && sameParts && sameLine(h, hinge, moduleSize)) {
                    // Turning the head part about the other's axis: the same
                    // sense when body and head parts match and axes agree.
                    const double axes = h.axis.dot(hinge.axis) > 0 ? 1.0 : -1.0;
                    loop.sharedWith = other;
                    loop.sign = h.bodyPart == hinge.bodyPart ? axes : -axes;
                    break;
                }
            }
            tree.loopHinges.push_back(loop);
            continue;
        }
        if (e.hinge)
            treeHinges.push_back(e.moduleA);
        component[at(std::max(ra, rb))] = std::min(ra, rb);
        adjacent[at(e.a)].push_back(index);
        adjacent[at(e.b)].push_back(index);
    }

    tree.frame.assign(at(halves), Eigen::Vector3d::Zero());
    tree.parent.assign(at(halves), -1);
    std::vector<bool> seen(at(halves), false);
    tree.root = halfIndex(1, false);
    tree.frame[at(tree.root)] = model.hinges.front().anchor;
    seen[at(tree.root)] = true;
    std::queue<int> queue;
    queue.push(tree.root);
    while (!queue.empty()) {
        const int h = queue.front();
        queue.pop();
        for (std::size_t index : adjacent[at(h)]) {
            const Edge &e = edges[index];
            const int child = e.a == h ? e.b : e.a;
            if (seen[at(child)])
                continue;
            seen[at(child)] = true;
            tree.frame[at(child)] = e.anchor;
            tree.parent[at(child)] = h;
            TreeJoint joint{e.hinge, e.moduleA, e.moduleB, h, child, false, Eigen::Vector3d::Zero()};
            if (e.hinge) {
                const HingeSpec &hinge = model.hinges[at(e.moduleA - 1)];
                joint.moves = !hinge.locked;
                // A joint turns the child relative to the parent: when the
                // parent is the head half, the body turns the other way about
                // the axis, so the angle still means the module's.
                joint.axis = model.halves[at(h)].head ? Eigen::Vector3d(-hinge.axis) : hinge.axis;
            }
            tree.joints.push_back(joint);
            queue.push(child);
        }
    }
    return tree;
}

std::string halfName(const HalfBox &half)
{
    return "m" + std::to_string(half.moduleId) + (half.head ? "_head" : "_body");
}

Eigen::Vector3d boxInertia(double mass, const Eigen::Vector3d &s)
{
    return {mass / 12 * (s.y() * s.y() + s.z() * s.z()), mass / 12 * (s.x() * s.x() + s.z() * s.z()),
            mass / 12 * (s.x() * s.x() + s.y() * s.y())};
}

Eigen::Vector3d halfColour(const HalfBox &half)
{
    const auto rgb = moduleRgb(half.moduleId);
    const double shade = half.head ? kHeadShade : 1.0;
    return Eigen::Vector3d(rgb[0], rgb[1], rgb[2]) * shade;
}

} // namespace loco
