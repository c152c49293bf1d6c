// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace loco {

enum class StepSolver { Step, QuickStep };

// Every physical constant of a simulation, in SI units. Written into every
// result: fitness moves a lot with dt, ERP, CFM and the solver. The defaults
// and the reasons for them are in docs/simulation.md.
struct SimConfig
{
    double dt = 0.01;                 // s, physics and CPG step
    StepSolver solver = StepSolver::Step; // dWorldStep: bit-identical across threads
    int quickStepIterations = 20;     // only for QuickStep
    double erp = 0.2;
    double cfm = 1e-5;
    double gravity = -9.81;           // m/s², along z
    double friction = 1.0;            // Coulomb coefficient, module-ground and module-module
    int contactsPerPair = 4;          // most contact points between two touching geoms
    double moduleSize = 0.1;          // m, cube edge
    double moduleMass = 1.0;          // kg, both halves together
    double gain = 5.0;                // 1/s: motor velocity = gain × angle error
    double maxJointSpeed = 3.2;       // rad/s: -π/2..π/2 in about a second (thesis 2.1.1)
    double torqueLimit = 16.0;        // N·m: holds five modules cantilevered straight out
    double stuckTorque = 160.0;       // N·m a stuck gearbox resists with
    double stuckGain = 20.0;          // 1/s: how hard a stuck hinge is held at its angle
    double settleTime = 0.2;          // s with all targets 0 before the gait starts, plus the
                                      // time stuck hinges need to reach their angles
    // Plausibility guard: beyond these the evaluation is marked unstable.
    double maxLinearSpeed = 5.0;      // m/s, any body
    double maxAngularSpeed = 60.0;    // rad/s, any body
    double minHeight = -0.05;         // m, any body centre below this is under the ground
    double maxJointDrift = 0.02;      // m, hinge anchors of the two bodies apart
    double maxHeight = 2.0;           // m, any body centre above this has been flung

    bool operator==(const SimConfig &) const = default;
};

std::string_view solverName(StepSolver s);

// The reference path every faster one is measured against (docs/performance.md):
// dWorldStep with up to four contacts per touching pair, the physics every
// result before the contact-rich speed-up was computed with.
SimConfig referenceSimConfig();

// The opt-in fast path: dWorldQuickStep (20 iterations), with each world's
// own constraint shuffles so results stay bit-identical across threads
// (steprandom.h). 2-5x faster on contact-rich robots but not accurate
// enough to be the default (docs/performance.md, "Contact-rich robots").
SimConfig fastSimConfig();

// One numeric field of SimConfig: its key in files and on the command line
// (as written in gaits' "sim_config"), and the range a simulation accepts.
struct SimConfigField
{
    const char *name;
    double SimConfig::*member = nullptr; // set for double fields
    int SimConfig::*intMember = nullptr; // set for integer fields
    double lower;
    double upper;
    bool lowerOpen;                      // lower itself is not allowed
    const char *unit;
};

// Every numeric field, in the order files list them.
std::span<const SimConfigField> simConfigFields();
const SimConfigField *simConfigField(std::string_view name);
double fieldValue(const SimConfig &config, const SimConfigField &field);
void setFieldValue(SimConfig &config, const SimConfigField &field, double value);
// For a value outside the field's range, an Error of no file whose message
// is "must be in (0, 0.1] s".
Result<void> checkFieldValue(const SimConfigField &field, double value);
// The first field outside its range, as "friction must be in [0, 10]"; ok
// for a config a simulation accepts.
Result<void> validateSimConfig(const SimConfig &config);

} // namespace loco
