// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "result.h"
#include "sim/modulescales.h"
#include "sim/servoeffects.h"
#include "sim/simconfig.h"

#include <QByteArray>

#include <optional>
#include <string>
#include <vector>

namespace loco {

// How one simulated robot differs from the studio's simulator
// (docs/robot-profile.md): SimConfig fields by the names gaits record them,
// per-module scales, servo effects, and for the MuJoCo engine the servos'
// damping. Read by loco-robotd --profile.
struct RobotProfile
{
    std::string name;                    // "name", else the file's base name
    std::string description;
    SimConfig config;                    // the defaults with the profile's fields
    std::vector<std::string> simFields;  // the SimConfig fields it sets, in file order
    ModuleScales scales;                 // lists of the robot's module count, or empty
    ServoEffects effects;
    std::optional<double> servoKv;       // N·m·s/rad, MuJoCo's servo damping
};

// One key of the format besides the SimConfig fields: its name, range and
// unit, for the parser, the docs and --help.
struct ProfileKey
{
    const char *name;
    double lower;
    double upper;
    bool lowerOpen;
    const char *unit;
};
std::span<const ProfileKey> profileEffectKeys();  // latency_ms … servo_kv, seed
std::span<const char *const> profileScaleKeys();  // gain_scale, torque_scale, mass_scale

// Parses a profile for a robot of `moduleCount` modules. Every error names
// `file`, the line and column of the key (or of the JSON fault) and what was
// expected: an unknown key, a wrong type, a value out of range, a list of
// the wrong length for the robot.
Result<RobotProfile> parseRobotProfile(const QByteArray &json, const std::string &file, int moduleCount);
Result<RobotProfile> loadRobotProfile(const std::string &path, int moduleCount);

} // namespace loco
