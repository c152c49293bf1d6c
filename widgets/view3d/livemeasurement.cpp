#include "livemeasurement.h"

#include "sim/heading.h"

#include <algorithm>

namespace loco {

namespace {

// A trail point every 2 cm of travel keeps long runs cheap to draw.
constexpr double kTrailStep = 0.02;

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
    *this = LiveMeasurement();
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
    if (m_trail.empty() || (m_trail.back() - mean).head<2>().norm() >= kTrailStep)
        m_trail.push_back(mean);
}

} // namespace loco
