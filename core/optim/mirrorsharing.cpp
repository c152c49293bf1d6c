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
    for (Eigen::Index k = 0; k + 1 < n; ++k) {
        s.m_bounds.lower[k] = specs[static_cast<std::size_t>(k % 3)].lower;
        s.m_bounds.upper[k] = specs[static_cast<std::size_t>(k % 3)].upper;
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
    Eigen::VectorXd full(fullSize());
    const double offset = reduced[reduced.size() - 1];
    for (int i = 0; i < m_moduleCount; ++i) {
        const auto &follower = m_of[static_cast<std::size_t>(i)];
        const int slot = follower ? follower->leader : m_leaderSlot[static_cast<std::size_t>(i)];
        full.segment<3>(3 * i) = reduced.segment<3>(3 * slot);
        if (follower)
            full[3 * i + 2] = wrap(full[3 * i + 2] + offset + (follower->flipped ? std::numbers::pi : 0.0));
    }
    return full;
}

Eigen::VectorXd MirrorSharing::reduce(const Eigen::VectorXd &full) const
{
    Eigen::VectorXd reduced(reducedSize());
    for (std::size_t slot = 0; slot < m_leaders.size(); ++slot)
        reduced.segment<3>(3 * static_cast<Eigen::Index>(slot)) = full.segment<3>(3 * m_leaders[slot]);
    reduced[reduced.size() - 1] = 0;
    for (int i = 0; i < m_moduleCount; ++i) {
        if (const auto &f = m_of[static_cast<std::size_t>(i)]) {
            const double leaderPhase = full[3 * m_leaders[static_cast<std::size_t>(f->leader)] + 2];
            reduced[reduced.size() - 1] = wrap(full[3 * i + 2] - leaderPhase - (f->flipped ? std::numbers::pi : 0.0));
            break;
        }
    }
    return reduced;
}

} // namespace loco
