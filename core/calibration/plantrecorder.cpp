// SPDX-License-Identifier: GPL-3.0-or-later
#include "plantrecorder.h"

#include <QDateTime>

#include <algorithm>
#include <cmath>

namespace loco {

namespace {

// A pose every this many seconds: an overhead tracker's rate.
constexpr double kPoseInterval = 0.05;

CalibrationPose poseAt(double t, const PlantPose &p)
{
    return {t, p.x, p.y, p.heading};
}

} // namespace

CalibrationRecording recordFromPlant(RobotPlant &plant, const Organism &organism, const std::vector<Probe> &probes,
                                     const std::string &source, const std::function<bool(int, int)> &progress)
{
    CalibrationRecording r;
    r.robotId = "plant";
    r.firmware = source;
    r.organismName = organism.name();
    r.organismHash = organism.contentHash();
    r.moduleCount = organism.moduleCount();
    r.date = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    r.source = source;
    const double dt = plant.dt();
    const int poseEvery = std::max(1, static_cast<int>(std::lround(kPoseInterval / dt)));
    for (const Probe &probe : probes) {
        plant.reset();
        ProbeRecording rec{probe, {}, {}};
        rec.poses.push_back(poseAt(0, plant.pose()));
        const int perSetpoint = std::max(1, static_cast<int>(std::lround(probe.period / dt)));
        long long step = 0;
        for (const std::vector<double> &targets : probe.targets) {
            for (int k = 0; k < perSetpoint; ++k) {
                // As a robot's control loop: measure, then steer to the target.
                rec.telemetry.push_back({static_cast<double>(step) * dt, targets, plant.angles()});
                plant.step(targets);
                ++step;
                if (step % poseEvery == 0)
                    rec.poses.push_back(poseAt(static_cast<double>(step) * dt, plant.pose()));
            }
        }
        r.probes.push_back(std::move(rec));
        if (progress && !progress(static_cast<int>(r.probes.size()), static_cast<int>(probes.size())))
            break;
    }
    return r;
}

} // namespace loco
