// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibrationrecording.h"
#include "organism/organism.h"
#include "sim/modulescales.h"
#include "sim/simconfig.h"

#include <string>
#include <vector>

namespace loco {

// The displacement of one whole-body probe in the frame the robot faced
// when it began (m): forward along its start heading, left of it.
struct ProbeDisplacement
{
    std::string probe;
    double forward = 0;
    double left = 0;
};

// How far the simulator is from a recording under one SimConfig.
struct ReplayResiduals
{
    double cost = 0;                    // what the fit minimises (docs/calibration.md, "Cost")
    double jointRms = 0;                // rad, every sample of every probe and module
    std::vector<double> moduleRms;      // rad, per module
    double displacementRms = 0;         // m, whole-body probes with poses; 0 without
    std::vector<ProbeDisplacement> recorded;  // whole-body probes with poses
    std::vector<ProbeDisplacement> predicted; // the same probes in the simulator
    int implausible = 0;                // probes the plausibility guard stopped
};

// Replays each probe's commanded angles in the ODE simulator (a fresh
// SteppingSession per probe, starting at rest like the recorded robot) and
// compares what it measures with what the robot measured. Deterministic:
// same recording and config, bit-identical residuals.
class CalibrationReplay final
{
public:
    // A joint-RMS error of 1 rad costs as much as a displacement error of
    // this many metres (docs/calibration.md).
    static constexpr double kMetresPerRadian = 0.1;
    // Added per probe that went implausible: far above any real residual.
    static constexpr double kImplausibleCost = 10.0;

    // The recording must be of `organism` (same module count).
    CalibrationReplay(const Organism &organism, const CalibrationRecording &recording);

    ReplayResiduals evaluate(const SimConfig &config, const ModuleScales &scales = {}) const;
    // evaluate() calls so far (the fit's "simulations used").
    long long evaluations() const { return m_evaluations; }

private:
    struct PreparedProbe
    {
        std::vector<std::vector<double>> stepTargets; // per simulator step, built for one dt
        std::vector<int> sampleSteps;                 // telemetry sample → steps done when it was taken
        bool hasDisplacement = false;
        int firstPoseStep = 0, lastPoseStep = 0;
        ProbeDisplacement recorded;
    };
    const std::vector<PreparedProbe> &prepared(double dt) const;

    const Organism &m_organism;
    const CalibrationRecording &m_recording;
    mutable double m_preparedDt = 0;
    mutable std::vector<PreparedProbe> m_prepared;
    mutable long long m_evaluations = 0;
};

// The displacement between two poses, in the frame of the first.
ProbeDisplacement displacementBetween(const std::string &probe, double x0, double y0, double heading0, double x1,
                                      double y1);

} // namespace loco
