// SPDX-License-Identifier: GPL-3.0-or-later
#include "walktrace.h"

#include "motionlimiter.h"

#include "cpg/cpg.h"

#include <cmath>

namespace loco {

WalkTrace recordWalk(RobotPlant &plant, const Gait &gait, double seconds, std::span<const TimedFailure> failures,
                     double hingeLimit, double maxSlew)
{
    WalkTrace trace;
    const int m = plant.moduleCount();
    auto cpg = makeCpg(gait.kind, m, gait.parameters);
    if (!cpg)
        return trace;
    trace.moduleCount = m;
    plant.reset();
    plant.setFailures({});
    MotionLimiter limiter(m, hingeLimit, maxSlew);
    const double dt = plant.dt();
    const auto steps = static_cast<std::size_t>(std::llround(seconds / dt));
    const auto mm = static_cast<std::size_t>(m);
    trace.timeUs.reserve(steps);
    trace.commanded.reserve(steps * mm);
    trace.angles.reserve(steps * mm);
    trace.rates.reserve(steps * mm);
    std::size_t nextFailure = 0;
    for (std::size_t i = 0; i < steps; ++i) {
        const double t = double(i) * dt;
        while (nextFailure < failures.size() && t >= failures[nextFailure].atSeconds)
            plant.setFailures(failures[nextFailure++].failures);
        limiter.apply(cpg->targets(), dt);
        const std::vector<double> &cmd = limiter.commands();
        // What the control loop sees at this period: the command it sends
        // now and the angles measured before sending it.
        trace.timeUs.push_back(static_cast<std::uint64_t>(std::llround(t * 1e6)));
        trace.commanded.insert(trace.commanded.end(), cmd.begin(), cmd.end());
        trace.angles.insert(trace.angles.end(), plant.angles().begin(), plant.angles().end());
        trace.rates.insert(trace.rates.end(), plant.rates().begin(), plant.rates().end());
        plant.step(cmd);
        cpg->step(dt, plant.angles());
    }
    return trace;
}

} // namespace loco
