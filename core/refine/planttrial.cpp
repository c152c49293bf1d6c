// SPDX-License-Identifier: GPL-3.0-or-later
#include "planttrial.h"

#include "contract.h"
#include "cpg/cpg.h"
#include "sim/heading.h"

#include <cmath>
#include <vector>

namespace loco {

TrialOutcome runPlantTrial(RobotPlant &plant, CpgKind kind, std::span<const double> parameters,
                           const PlantTrialSettings &settings)
{
    std::unique_ptr<Cpg> cpg = makeCpg(kind, plant.moduleCount(), parameters);
    if (!cpg)
        contractViolation("refine: a trial's parameters must fit the plant's CPG");
    plant.reset();
    const int resetsBefore = plant.resets();
    const double dt = plant.dt();
    const std::vector<double> rest(static_cast<std::size_t>(plant.moduleCount()), 0.0);
    const long long settleSteps = std::llround(settings.settle / dt);
    for (long long s = 0; s < settleSteps; ++s)
        plant.step(rest);
    const PlantPose start = plant.pose();
    double heading = start.heading; // unwrapped
    const long long steps = std::llround(settings.seconds / dt);
    bool unstable = plant.resets() != resetsBefore;
    for (long long s = 0; s < steps && !unstable; ++s) {
        cpg->step(dt, plant.angles());
        plant.step(cpg->targets());
        unstable = plant.resets() != resetsBefore;
        heading = unwrapAngle(heading, plant.pose().heading);
    }
    TrialOutcome out;
    if (unstable) {
        out.unstable = true;
        out.fitness = kUnstableFitness;
        return out;
    }
    const PlantPose end = plant.pose();
    out.motion = Motion{end.x - start.x, end.y - start.y, heading - start.heading};
    out.fitness = taskFitness(settings.task, out.motion, settings.weights, settings.moduleLength);
    return out;
}

} // namespace loco
