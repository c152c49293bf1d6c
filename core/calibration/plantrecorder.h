// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibrationrecording.h"
#include "organism/organism.h"
#include "sim/robotplant.h"

#include <functional>
#include <string>
#include <vector>

namespace loco {

// Records the probes on a robot plant stepped in this process (an ODE
// SteppingSession with other physics, a MuJoCo plant, either inside servo
// effects): the plant is reset before each probe, steps its own dt, holds
// each setpoint for the probe's period, and reports what a robot would:
// per step the target it was given and the angles it measured, and its
// pose as a tracker sees it. `progress(done, total)` after each probe;
// returning false stops and gives the probes recorded so far.
CalibrationRecording recordFromPlant(RobotPlant &plant, const Organism &organism, const std::vector<Probe> &probes,
                                     const std::string &source,
                                     const std::function<bool(int done, int total)> &progress = {});

} // namespace loco
