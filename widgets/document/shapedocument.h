// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "shaperun.h"
#include "studiodocument.h"

namespace loco {

// A new document for one shape a search scored: the shape, its gait
// selected, and the settings of `base` (the project it was suggested in)
// with the physics, task, CPG and evaluation time the shape was scored
// with, so the gait plays as it was measured. No file, no shape run of its
// own: it is a fresh piece of work.
StudioDocument::Content shapeDocumentContent(const ShapeRun &run, const ShapeResult &shape,
                                             const OptimizerSettings &base);

} // namespace loco
