// SPDX-License-Identifier: GPL-3.0-or-later
#include "robotmodel.h"

#include <cmath>
#include <numeric>

namespace loco {

namespace {

Eigen::Vector3d unit(Direction d)
{
    return {double(columnStep(d)), double(-rowStep(d)), 0.0};
}

class UnionFind
{
public:
    explicit UnionFind(int n) : m_parent(static_cast<std::size_t>(n)) { std::iota(m_parent.begin(), m_parent.end(), 0); }
    int find(int i)
    {
        while (m_parent[static_cast<std::size_t>(i)] != i)
            i = m_parent[static_cast<std::size_t>(i)] = m_parent[static_cast<std::size_t>(m_parent[static_cast<std::size_t>(i)])];
        return i;
    }
    void unite(int a, int b)
    {
        a = find(a);
        b = find(b);
        if (a != b)
            m_parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }

private:
    std::vector<int> m_parent;
};

int halfIndex(int moduleId, bool head)
{
    return 2 * (moduleId - 1) + (head ? 1 : 0);
}

// Two axis-aligned boxes that meet face to face with identical faces form one box.
bool tryMerge(CollisionBox &a, const CollisionBox &b, double eps)
{
    for (int k = 0; k < 3; ++k) {
        bool sameFace = true;
        for (int j = 0; j < 3; ++j)
            if (j != k)
                sameFace = sameFace && std::abs(a.centre[j] - b.centre[j]) < eps && std::abs(a.size[j] - b.size[j]) < eps;
        if (!sameFace || std::abs(std::abs(a.centre[k] - b.centre[k]) - (a.size[k] + b.size[k]) / 2) > eps)
            continue;
        const double lo = std::min(a.centre[k] - a.size[k] / 2, b.centre[k] - b.size[k] / 2);
        const double hi = std::max(a.centre[k] + a.size[k] / 2, b.centre[k] + b.size[k] / 2);
        a.centre[k] = (lo + hi) / 2;
        a.size[k] = hi - lo;
        a.modules.insert(a.modules.end(), b.modules.begin(), b.modules.end());
        return true;
    }
    return false;
}

std::vector<CollisionBox> mergedBoxes(const RobotModel &model, int part, double eps)
{
    std::vector<CollisionBox> boxes;
    for (int h : model.parts[static_cast<std::size_t>(part)].halves) {
        const HalfBox &half = model.halves[static_cast<std::size_t>(h)];
        boxes.push_back({part, half.centre, half.size, {half.moduleId}});
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
                if (tryMerge(boxes[i], boxes[j], eps)) {
                    boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
                    merged = true;
                }
    }
    return boxes;
}

} // namespace

RobotModel buildRobotModel(const Organism &organism, double size)
{
    RobotModel model;
    const int m = organism.moduleCount();
    model.docked.assign(static_cast<std::size_t>(m + 1), std::vector<bool>(static_cast<std::size_t>(m + 1), false));
    UnionFind groups(2 * m);

    for (const Module &mod : organism.modules()) {
        const Eigen::Vector3d centre(size * mod.col, -size * mod.row, size / 2);
        const Eigen::Vector3d head = unit(mod.orientation.head);
        // Each half is the cube cut in two across the head direction.
        Eigen::Vector3d halfSize(size, size, size);
        halfSize += head.cwiseAbs() * (-size / 2);
        model.halves.push_back({mod.id, false, 0, centre - head * (size / 4), halfSize});
        model.halves.push_back({mod.id, true, 0, centre + head * (size / 4), halfSize});

        const Axis a = hingeAxis(mod.orientation);
        model.hinges.push_back({mod.id, 0, 0, centre, Eigen::Vector3d(a.x, a.y, a.z), false});

        for (const Neighbor &n : organism.neighbors(mod.id)) {
            const Module &other = organism.module(n.moduleId);
            const bool mine = mod.orientation.head == n.side;
            const bool theirs = other.orientation.head == opposite(n.side);
            groups.unite(halfIndex(mod.id, mine), halfIndex(other.id, theirs));
            model.docked[static_cast<std::size_t>(mod.id)][static_cast<std::size_t>(other.id)] = true;
        }
    }

    // Number the parts in order of their first half, so the layout is stable.
    std::vector<int> partOfRoot(static_cast<std::size_t>(2 * m), -1);
    for (int h = 0; h < 2 * m; ++h) {
        const int root = groups.find(h);
        int &part = partOfRoot[static_cast<std::size_t>(root)];
        if (part < 0) {
            part = static_cast<int>(model.parts.size());
            model.parts.emplace_back();
        }
        model.halves[static_cast<std::size_t>(h)].part = part;
        model.parts[static_cast<std::size_t>(part)].halves.push_back(h);
    }
    for (HingeSpec &hinge : model.hinges) {
        hinge.bodyPart = model.halves[static_cast<std::size_t>(halfIndex(hinge.moduleId, false))].part;
        hinge.headPart = model.halves[static_cast<std::size_t>(halfIndex(hinge.moduleId, true))].part;
        hinge.locked = hinge.bodyPart == hinge.headPart;
    }
    for (int p = 0; p < static_cast<int>(model.parts.size()); ++p)
        for (CollisionBox &box : mergedBoxes(model, p, size * 1e-6))
            model.boxes.push_back(std::move(box));
    return model;
}

} // namespace loco
