// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "cpg/cpgkind.h"
#include "organism/organism.h"
#include "render/camera.h"
#include "sim/failurescenario.h"
#include "sim/simconfig.h"
#include "sim/worldsnapshot.h"

#include <QImage>
#include <QMetaType>

#include <cstdint>
#include <vector>

namespace loco {

// What the live view plays: a robot, its failures and one gait, looped.
struct SimScene
{
    Organism organism;
    SimConfig config;
    FailureScenario failures;
    CpgKind kind = CpgKind::Sine;
    std::vector<double> parameters;
    double duration = 10.0;    // s of gait per loop
};

// One rendered picture with what it shows, so the GUI projects overlays and
// picks modules with exactly the camera and poses of the image.
struct SimFrame
{
    QImage image;              // RGB32, the viewport size in device pixels; null if drawing failed
    WorldSnapshot snapshot;
    Camera camera;             // as rendered (follow already applied)
    std::uint64_t scene = 0;   // SimulationWorker::setScene()'s generation
};

} // namespace loco

Q_DECLARE_METATYPE(loco::SimFrame)
