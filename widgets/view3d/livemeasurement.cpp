// SPDX-License-Identifier: GPL-3.0-or-later
#include "livemeasurement.h"

#include "sim/heading.h"

#include <algorithm>

namespace loco {

namespace {

// A trail point every 2 cm of travel keeps long runs cheap to draw.
constexpr double kTrailStep = 0.02;

void appendIfMoved(std::vector<Eigen::Vector3d> &trail, const Eigen::Vector3d &point)
{
    if (trail.empty() || (trail.back() - point).head<2>().norm() >= kTrailStep)
        trail.push_back(point);
}

} // namespace

std::vector<Eigen::Vector3d> moduleCentres(const WorldSnapshot &snapshot)
{
    int modules = 0;
    for (const BoxSnapshot &box : snapshot.boxes)
        modules = std::max(modules, box.moduleId);
    std::vector<Eigen::Vector3d> sum(static_cast<std::size_t>(modules), Eigen::Vector3d::Zero());
    std::vector<int> count(static_cast<std::size_t>(modules), 0);
    for (const BoxSnapshot &box : snapshot.boxes) {
        if (box.moduleId < 1)
            continue;
        const auto i = static_cast<std::size_t>(box.moduleId - 1);
        sum[i] += Eigen::Vector3d(box.position[0], box.position[1], box.position[2]);
        ++count[i];
    }
    std::vector<Eigen::Vector3d> centres;
    for (std::size_t i = 0; i < sum.size(); ++i)
        if (count[i] > 0)
            centres.push_back(sum[i] / count[i]);
    return centres;
}

void LiveMeasurement::reset()
{
    std::vector<int> tracked = std::move(m_tracked);
    *this = LiveMeasurement();
    setTrackedModules(std::move(tracked));
}

void LiveMeasurement::setTrackedModules(std::vector<int> modules)
{
    std::sort(modules.begin(), modules.end());
    modules.erase(std::unique(modules.begin(), modules.end()), modules.end());
    std::vector<std::vector<Eigen::Vector3d>> trails;
    for (const int m : modules)
        trails.push_back(moduleTrail(m)); // a module still tracked keeps its trail
    m_tracked = std::move(modules);
    m_moduleTrails = std::move(trails);
}

const std::vector<Eigen::Vector3d> &LiveMeasurement::moduleTrail(int module) const
{
    static const std::vector<Eigen::Vector3d> kNone;
    const auto it = std::lower_bound(m_tracked.begin(), m_tracked.end(), module);
    if (it == m_tracked.end() || *it != module)
        return kNone;
    return m_moduleTrails[static_cast<std::size_t>(it - m_tracked.begin())];
}

void LiveMeasurement::add(const WorldSnapshot &snapshot)
{
    std::vector<Eigen::Vector3d> centres = moduleCentres(snapshot);
    if (centres.empty() || !centres.front().allFinite())
        return;
    if (m_start.empty() || snapshot.time < m_lastTime || centres.size() != m_start.size()) {
        reset();
        m_start = centres;
        m_startTime = m_lastTime = snapshot.time;
    }
    m_heading = unwrapAngle(m_heading, headingBetween(m_start, centres));
    m_motion = measureMotion(m_start, centres, m_heading);
    m_lastTime = snapshot.time;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d &c : centres)
        mean += c;
    mean /= static_cast<double>(centres.size());
    appendIfMoved(m_trail, mean);
    for (std::size_t i = 0; i < m_tracked.size(); ++i) {
        const auto module = static_cast<std::size_t>(m_tracked[i]);
        if (module >= 1 && module <= centres.size())
            appendIfMoved(m_moduleTrails[i], centres[module - 1]);
    }
}

} // namespace loco
