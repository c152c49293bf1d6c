// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "bounds.h"
#include "cpg/parameterlayout.h"
#include "organism/organism.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace loco {

// Sine CPG parameters shared between modules that mirror each other across
// the robot's long axis (the x axis through the middle of its rows): a pair
// has one frequency and one amplitude, and the second module's phase is the
// first's plus one offset common to every pair (plus pi for yaw hinges,
// whose positive angle turns the other way in the mirror). Modules on the
// axis or without a mirror partner keep their own f, A, phi. The quadruped's
// 48 parameters become 31, the lizard's 30 become 25.
//
// Reduced layout: f, A, phi of every module that is not the second of a
// pair, in module order, then the offset. Bounds as the sine CPG's, the
// offset in [0, 2 pi].
class MirrorSharing final
{
public:
    // nullopt when the organism has no mirrored pair.
    static std::optional<MirrorSharing> forOrganism(const Organism &organism);

    int fullSize() const { return static_cast<int>(ParameterLayout::kPerModule) * m_moduleCount; }
    // The leaders' oscillators laid out as a sine CPG's (ParameterLayout), then the offset.
    int reducedSize() const { return static_cast<int>(m_leaders.size() * ParameterLayout::kPerModule) + 1; }
    int pairCount() const;
    const Bounds &reducedBounds() const { return m_bounds; }

    // Per-module sine parameters of a reduced vector.
    Eigen::VectorXd expand(const Eigen::VectorXd &reduced) const;
    // The reduced vector nearest a per-module one: the leaders' values and
    // the first pair's phase offset.
    Eigen::VectorXd reduce(const Eigen::VectorXd &full) const;

private:
    struct Follower
    {
        int leader = 0;      // index into m_leaders
        bool flipped = false; // yaw: the mirror turns the other way
    };
    int m_moduleCount = 0;
    std::vector<int> m_leaders;                 // module index (0-based) of each leader
    std::vector<std::optional<Follower>> m_of;  // per module: its leader when it follows one
    std::vector<int> m_leaderSlot;              // per module: its slot among leaders, -1 for followers
    Bounds m_bounds;
};

} // namespace loco
