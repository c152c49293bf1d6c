// SPDX-License-Identifier: GPL-3.0-or-later
#include "mirrorsharing.h"

#include "cpg/cpg.h"

#include <cmath>
#include <numbers>

namespace loco {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

Direction mirrored(Direction d)
{
    switch (d) {
    case Direction::North: return Direction::South;
    case Direction::South: return Direction::North;
    default: return d;
    }
}

double wrap(double phase)
{
    phase = std::fmod(phase, kTwoPi);
    return phase < 0 ? phase + kTwoPi : phase;
}

// Index `k` of a parameter vector as Eigen wants it.
Eigen::Index at(std::size_t k)
{
    return static_cast<Eigen::Index>(k);
}

// The oscillator (f, A, phi) of module or leader slot `i` in a sine layout.
template<typename Vector>
auto oscillator(Vector &v, std::size_t i)
{
    return v.template segment<ParameterLayout::kPerModule>(at(ParameterLayout::frequency(i)));
}

} // namespace

std::optional<MirrorSharing> MirrorSharing::forOrganism(const Organism &organism)
{
    MirrorSharing s;
    s.m_moduleCount = organism.moduleCount();
    s.m_of.assign(static_cast<std::size_t>(s.m_moduleCount), std::nullopt);
    s.m_leaderSlot.assign(static_cast<std::size_t>(s.m_moduleCount), -1);
    const int lastRow = organism.rows() - 1;
    for (const Module &m : organism.modules()) {
        const int i = m.id - 1;
        const int mirrorRow = lastRow - m.row;
        const auto partner = organism.moduleAt(mirrorRow, m.col);
        const bool follows = mirrorRow < m.row && partner
                             && organism.module(*partner).orientation
                                    == Orientation{mirrored(m.orientation.head), m.orientation.kind};
        if (follows) {
            const int leader = s.m_leaderSlot[static_cast<std::size_t>(*partner - 1)];
            s.m_of[static_cast<std::size_t>(i)] = Follower{leader, m.orientation.kind == HingeKind::Yaw};
        } else {
            s.m_leaderSlot[static_cast<std::size_t>(i)] = static_cast<int>(s.m_leaders.size());
            s.m_leaders.push_back(i);
        }
    }
    if (s.pairCount() == 0)
        return std::nullopt;
    // Modules come in reading order, so a pair's upper module is always seen first.
    const auto specs = cpgParameterSpecs(CpgKind::Sine, 1);
    const auto n = static_cast<Eigen::Index>(s.reducedSize());
    s.m_bounds.lower.resize(n);
    s.m_bounds.upper.resize(n);
    // Every leader's f, A, phi have module 1's bounds (the sine CPG's are
    // the same for every module).
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        const auto same = static_cast<std::size_t>(k) % ParameterLayout::kPerModule;
        s.m_bounds.lower[k] = specs[same].lower;
        s.m_bounds.upper[k] = specs[same].upper;
    }
    s.m_bounds.lower[n - 1] = 0;
    s.m_bounds.upper[n - 1] = kTwoPi;
    return s;
}

int MirrorSharing::pairCount() const
{
    return m_moduleCount - static_cast<int>(m_leaders.size());
}

Eigen::VectorXd MirrorSharing::expand(const Eigen::VectorXd &reduced) const
{
    using L = ParameterLayout;
    Eigen::VectorXd full(fullSize());
    const double offset = reduced[reduced.size() - 1];
    for (std::size_t i = 0; i < static_cast<std::size_t>(m_moduleCount); ++i) {
        const auto &follower = m_of[i];
        const auto slot = static_cast<std::size_t>(follower ? follower->leader : m_leaderSlot[i]);
        oscillator(full, i) = oscillator(reduced, slot);
        if (follower)
            full[at(L::phase(i))] = wrap(full[at(L::phase(i))] + offset + (follower->flipped ? std::numbers::pi : 0.0));
    }
    return full;
}

Eigen::VectorXd MirrorSharing::reduce(const Eigen::VectorXd &full) const
{
    using L = ParameterLayout;
    Eigen::VectorXd reduced(reducedSize());
    for (std::size_t slot = 0; slot < m_leaders.size(); ++slot)
        oscillator(reduced, slot) = oscillator(full, static_cast<std::size_t>(m_leaders[slot]));
    reduced[reduced.size() - 1] = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(m_moduleCount); ++i) {
        if (const auto &f = m_of[i]) {
            const auto leader = static_cast<std::size_t>(m_leaders[static_cast<std::size_t>(f->leader)]);
            const double leaderPhase = full[at(L::phase(leader))];
            reduced[reduced.size() - 1] =
                wrap(full[at(L::phase(i))] - leaderPhase - (f->flipped ? std::numbers::pi : 0.0));
            break;
        }
    }
    return reduced;
}

} // namespace loco
