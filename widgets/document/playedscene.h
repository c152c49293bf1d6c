// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "namedgait.h"
#include "organism/organism.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"

#include <optional>

namespace loco {

// The one answer to "what is played, with what physics"
// (StudioDocument::playedScene): the live view plays it, the Hardware dock
// pushes it and simulates it for comparison, the parameter editor shows it,
// every export writes it.
//
// The gait is the current gait when it fits the robot (gaitFitsOrganism),
// else the built-in travelling wave. A stored gait plays with the physics it
// records (it was scored with them); the built-in wave, which belongs to no
// run, plays with the document's physics (the Optimizer dock's), and its
// gait carries them, so its firmware's LOCO_GAIT_DT is the document's dt.
struct PlayedScene
{
    Organism organism;            // the valid robot
    NamedGait gait;               // what plays
    SimConfig config;             // its physics: gait.gait.config
    FailureScenario failures;     // the document's
    double duration = 10.0;       // s of gait per loop
    bool builtInWave = false;
    // The current gait when it was made for another robot: the wave plays
    // in its place. It is what the user chose, so the Hardware dock still
    // offers it (the robot's own check refuses it) and exports refuse.
    std::optional<NamedGait> refused;

    const NamedGait &chosen() const { return refused ? *refused : gait; }
};

} // namespace loco
