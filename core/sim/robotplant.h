// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "failurescenario.h"

#include <span>
#include <string>
#include <vector>

namespace loco {

// Where the organism is on the floor: the mean of its module centres and
// its heading change since the rest pose (rad, counter-clockwise positive,
// in (-π, π]; sim/heading.h), as an external tracker would see it.
struct PlantPose
{
    double x = 0;
    double y = 0;
    double heading = 0;
};

// A simulated robot body driven one step at a time: per-module target angles
// in, measured angles and rates out, the true pose for a tracker. The robot
// emulator steps one in real time; the ODE simulator (SteppingSession) and
// MuJoCo (core/mujoco) are two, and servo effects wrap either
// (ServoEffectPlant). Plain C++: no Qt, no clock.
class RobotPlant
{
public:
    virtual ~RobotPlant() = default;

    // Back to the rest pose: flat on the ground, every hinge at 0, time 0.
    virtual void reset() = 0;
    // One step of dt() towards `targets` (rad, one per module; missing ones
    // are 0). An implausible state (the guard's limits, SimConfig) resets
    // the plant and keeps the reason in lastProblem().
    virtual void step(std::span<const double> targets) = 0;
    virtual void setFailures(const FailureScenario &failures) = 0;

    // Hinge angles as the robot reports them (rad) and their rates (rad/s).
    virtual const std::vector<double> &angles() const = 0;
    virtual const std::vector<double> &rates() const = 0;
    virtual PlantPose pose() const = 0;

    virtual double dt() const = 0;
    virtual int moduleCount() const = 0;
    virtual const std::string &lastProblem() const = 0;
    virtual int resets() const = 0;
};

} // namespace loco
