// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "fitness/task.h"
#include "sim/worldsnapshot.h"

#include <Eigen/Core>

#include <vector>

namespace loco {

// What the live view measures as the gait plays, from the frames it shows:
// the trail of the organism's centre (mean of the module centres, as
// Eq. 4.1 measures displacement), the displacement and the unwrapped
// heading change since the loop started, and the trails of the modules the
// user chose. A frame earlier than the last one (the loop restarted, a new
// scene) starts again; the choice of modules stays.
class LiveMeasurement final
{
public:
    void reset();
    void add(const WorldSnapshot &snapshot);

    bool isEmpty() const { return m_start.empty(); }
    const std::vector<Eigen::Vector3d> &trail() const { return m_trail; }
    // Modules (ids from 1) whose own trail is kept from the next frame on.
    void setTrackedModules(std::vector<int> modules);
    const std::vector<int> &trackedModules() const { return m_tracked; }
    // The trail of a tracked module (empty for any other).
    const std::vector<Eigen::Vector3d> &moduleTrail(int module) const;
    // Since the first frame of this loop, in metres and radians.
    const Motion &motion() const { return m_motion; }
    double seconds() const { return m_lastTime - m_startTime; }

private:
    std::vector<Eigen::Vector3d> m_start; // module centres at the loop's first frame
    std::vector<Eigen::Vector3d> m_trail;
    std::vector<int> m_tracked;                            // ascending
    std::vector<std::vector<Eigen::Vector3d>> m_moduleTrails; // one per tracked module
    Motion m_motion;
    double m_heading = 0; // unwrapped
    double m_startTime = 0;
    double m_lastTime = 0;
};

// Module centres (the mean of each module's boxes), by module id.
std::vector<Eigen::Vector3d> moduleCentres(const WorldSnapshot &snapshot);

} // namespace loco
