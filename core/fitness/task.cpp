// SPDX-License-Identifier: GPL-3.0-or-later
#include "task.h"

#include <cmath>

namespace loco {

std::string_view taskName(Task task)
{
    switch (task) {
    case Task::Forward: return "forward";
    case Task::Backward: return "backward";
    case Task::RotateLeft: return "rotate-left";
    case Task::RotateRight: return "rotate-right";
    }
    return "forward";
}

std::optional<Task> taskFromName(std::string_view name)
{
    if (name == "forward" || name == "move-forward") return Task::Forward;
    if (name == "backward" || name == "move-backward") return Task::Backward;
    if (name == "rotate-left") return Task::RotateLeft;
    if (name == "rotate-right") return Task::RotateRight;
    return std::nullopt;
}

Motion measureMotion(const std::vector<Eigen::Vector3d> &start, const std::vector<Eigen::Vector3d> &end,
                     double headingChange)
{
    Motion motion;
    const std::size_t n = std::min(start.size(), end.size());
    for (std::size_t i = 0; i < n; ++i) {
        motion.dx += end[i].x() - start[i].x();
        motion.dy += end[i].y() - start[i].y();
    }
    if (n > 0) {
        motion.dx /= double(n);
        motion.dy /= double(n);
    }
    motion.dheading = headingChange;
    return motion;
}

double taskFitness(Task task, const Motion &m, const FitnessWeights &w, double moduleLength)
{
    const double dx = m.dx / moduleLength;
    const double drift = std::hypot(m.dx, m.dy) / moduleLength;
    switch (task) {
    case Task::Forward: return w.a * dx - w.b * std::fabs(m.dheading);
    case Task::Backward: return -w.a * dx - w.b * std::fabs(m.dheading);
    case Task::RotateLeft: return w.b * m.dheading - w.a * drift;
    case Task::RotateRight: return -w.b * m.dheading - w.a * drift;
    }
    return 0.0;
}

} // namespace loco
