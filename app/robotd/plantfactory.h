// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hardware/robotprofile.h"
#include "organism/organism.h"
#include "sim/robotplant.h"

#include <memory>
#include <optional>
#include <string>

namespace loco {

// The engines loco-robotd can run a robot on.
enum class Engine { Ode, Mujoco };

std::optional<Engine> engineFromName(const std::string &name);
const char *engineName(Engine engine);
// Whether this build has the engine (MuJoCo is optional at build time).
bool engineAvailable(Engine engine);

// The robot the emulator steps: the engine's plant with the profile's
// SimConfig and per-module scales, inside the profile's servo effects when
// it has any. No profile: the studio's default physics, exactly.
Result<std::unique_ptr<RobotPlant>> makePlant(Engine engine, const Organism &organism,
                                              const std::optional<RobotProfile> &profile);

} // namespace loco
