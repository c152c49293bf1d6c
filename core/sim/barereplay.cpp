// SPDX-License-Identifier: GPL-3.0-or-later
#include "barereplay.h"

#include "odeworld.h"

#include <chrono>

namespace loco {

namespace {

using Clock = std::chrono::steady_clock;

void profiledStep(OdeWorld &world, StepProfile &profile)
{
    const auto start = Clock::now();
    world.collide();
    const auto collided = Clock::now();
    world.solve();
    const auto solved = Clock::now();
    profile.collideSeconds += std::chrono::duration<double>(collided - start).count();
    profile.solveSeconds += std::chrono::duration<double>(solved - collided).count();
    profile.contacts += world.contactCount();
    for (int i = 0; i < world.moduleCount(); ++i)
        profile.hingeRows += world.hingeLocked(i) ? 0 : 6;
}

} // namespace

BareReplayResult replayBare(const RobotModel &model, const SimConfig &config, const std::vector<double> &motorLog,
                            StepProfile *profile)
{
    OdeWorld world(model, config);
    const int m = world.moduleCount();
    const std::size_t perStep = static_cast<std::size_t>(2 * m);
    BareReplayResult result;
    for (std::size_t at = 0; at + perStep <= motorLog.size(); at += perStep) {
        for (int i = 0; i < m; ++i)
            world.setMotor(i, motorLog[at + 2 * static_cast<std::size_t>(i)],
                           motorLog[at + 2 * static_cast<std::size_t>(i) + 1]);
        if (profile)
            profiledStep(world, *profile);
        else
            world.step();
        ++result.steps;
    }
    for (dBodyID body : world.bodies()) {
        const dReal *p = dBodyGetPosition(body);
        result.bodyPositions.emplace_back(p[0], p[1], p[2]);
    }
    return result;
}

} // namespace loco
