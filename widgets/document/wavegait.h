#pragma once

#include "gait/gait.h"
#include "organism/organism.h"
#include "studiodocument.h"

#include <optional>

namespace loco {

// The thesis's hand-set travelling wave (c = −3, A = π/5, f = 0.2 Hz, as
// `loco gait wave` writes it): what the studio plays when no gait fits.
Gait travellingWaveGait(const Organism &organism);

// What the view plays and the robot would be sent: the document's current
// gait, else (no gait chosen) the built-in travelling wave for a valid
// robot; none for an invalid robot.
std::optional<NamedGait> playedGait(const StudioDocument &document);
QString builtInWaveName(); // "Travelling wave (built in)", in the user's language

} // namespace loco
