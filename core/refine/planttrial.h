// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "fitness/task.h"
#include "sim/robotplant.h"

#include <span>

namespace loco {

// What one trial measured: the task fitness and the motion it comes from.
struct TrialOutcome
{
    double fitness = 0;
    Motion motion;
    bool unstable = false;   // the plant's guard reset it: fitness is kUnstableFitness
};

// How a trial is scored, as the gait is.
struct PlantTrialSettings
{
    double seconds = 10.0;   // of gait
    double settle = 0.2;     // s at rest before it, as the simulator settles
    Task task = Task::Forward;
    FitnessWeights weights;
    double moduleLength = 0.1; // m, SimConfig::moduleSize
};

// One trial on an in-process robot plant, as loco-robotd runs a gait and
// an overhead tracker measures it, without the network and the wall clock:
// from the rest pose, the CPG's targets every plant step for `seconds`,
// the motion from the plant's pose (mean module centre, heading unwrapped
// every step). Deterministic for a deterministic plant.
TrialOutcome runPlantTrial(RobotPlant &plant, CpgKind kind, std::span<const double> parameters,
                           const PlantTrialSettings &settings);

} // namespace loco
