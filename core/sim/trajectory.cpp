// SPDX-License-Identifier: GPL-3.0-or-later
#include "trajectory.h"

#include <cstdio>

namespace loco {

std::string Trajectory::toCsv() const
{
    std::string csv = "time";
    if (samples.empty())
        return csv + "\n";
    const TrajectorySample &first = samples.front();
    static const char *const kPose[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    for (std::size_t b = 0; b < first.bodies.size(); ++b)
        for (const char *c : kPose)
            csv += ",body" + std::to_string(b + 1) + "_" + c;
    for (std::size_t i = 0; i < first.targets.size(); ++i)
        csv += ",target" + std::to_string(i + 1);
    for (std::size_t i = 0; i < first.angles.size(); ++i)
        csv += ",angle" + std::to_string(i + 1);
    csv += '\n';
    char buf[32];
    auto put = [&](double v) {
        std::snprintf(buf, sizeof buf, ",%.9g", v);
        csv += buf;
    };
    for (const TrajectorySample &s : samples) {
        std::snprintf(buf, sizeof buf, "%.6f", s.time);
        csv += buf;
        for (const auto &pose : s.bodies)
            for (double v : pose)
                put(v);
        for (double v : s.targets)
            put(v);
        for (double v : s.angles)
            put(v);
        csv += '\n';
    }
    return csv;
}

} // namespace loco
