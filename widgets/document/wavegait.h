// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gait/gait.h"
#include "organism/organism.h"

#include <QString>

namespace loco {

// The thesis's hand-set travelling wave (c = −3, A = π/5, f = 0.2 Hz, as
// `loco gait wave` writes it) with the default physics. What the studio
// plays when no gait is chosen is StudioDocument::builtInWave(): this wave
// with the document's physics.
Gait travellingWaveGait(const Organism &organism);

QString builtInWaveName(); // "Travelling wave (built in)", in the user's language

} // namespace loco
