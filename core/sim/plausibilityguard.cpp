// SPDX-License-Identifier: GPL-3.0-or-later
#include "plausibilityguard.h"

#include <cmath>
#include <cstdio>

namespace loco {

namespace {

double norm3(const dReal *v)
{
    return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

std::string describe(const char *format, int index, double value, double limit)
{
    char buf[160];
    std::snprintf(buf, sizeof buf, format, index, value, limit);
    return buf;
}

} // namespace

std::string PlausibilityGuard::check(const OdeWorld &world) const
{
    const auto &bodies = world.bodies();
    for (std::size_t b = 0; b < bodies.size(); ++b) {
        const dReal *p = dBodyGetPosition(bodies[b]);
        const double speed = norm3(dBodyGetLinearVel(bodies[b]));
        const double spin = norm3(dBodyGetAngularVel(bodies[b]));
        const int id = static_cast<int>(b) + 1;
        if (!std::isfinite(p[0] + p[1] + p[2]) || !std::isfinite(speed) || !std::isfinite(spin))
            return describe("body %d has a non-finite state (%g, limit %g)", id, speed, 0.0);
        if (speed > m_config.maxLinearSpeed)
            return describe("body %d moves at %.3g m/s (limit %.3g)", id, speed, m_config.maxLinearSpeed);
        if (spin > m_config.maxAngularSpeed)
            return describe("body %d spins at %.3g rad/s (limit %.3g)", id, spin, m_config.maxAngularSpeed);
        if (p[2] < m_config.minHeight)
            return describe("body %d is below the ground at z = %.3g m (limit %.3g)", id, p[2], m_config.minHeight);
        if (p[2] > m_config.maxHeight)
            return describe("body %d was flung to z = %.3g m (limit %.3g)", id, p[2], m_config.maxHeight);
    }
    for (int i = 0; i < world.moduleCount(); ++i) {
        const double drift = world.hingeDrift(i);
        if (!(drift <= m_config.maxJointDrift))
            return describe("hinge of module %d came apart: anchors %.3g m apart (limit %.3g)", i + 1, drift,
                            m_config.maxJointDrift);
    }
    return {};
}

} // namespace loco
