// SPDX-License-Identifier: GPL-3.0-or-later
#include "calibrationreplay.h"

#include "sim/steppingsession.h"

#include <algorithm>
#include <cmath>

namespace loco {

ProbeDisplacement displacementBetween(const std::string &probe, double x0, double y0, double heading0, double x1,
                                      double y1)
{
    const double dx = x1 - x0, dy = y1 - y0;
    const double c = std::cos(heading0), s = std::sin(heading0);
    return {probe, c * dx + s * dy, -s * dx + c * dy};
}

CalibrationReplay::CalibrationReplay(const Organism &organism, const CalibrationRecording &recording)
    : m_organism(organism), m_recording(recording)
{
}

namespace {

int stepsAt(double t, double dt)
{
    return std::max(0, static_cast<int>(std::lround(t / dt)));
}

} // namespace

const std::vector<CalibrationReplay::PreparedProbe> &CalibrationReplay::prepared(double dt) const
{
    if (m_preparedDt == dt && !m_prepared.empty())
        return m_prepared;
    m_prepared.clear();
    const auto modules = static_cast<std::size_t>(m_organism.moduleCount());
    for (const ProbeRecording &rec : m_recording.probes) {
        PreparedProbe p;
        const int steps = stepsAt(rec.telemetry.back().t, dt);
        // Zero-order hold of the commanded angles: the step that starts at T
        // steers to the last sample taken by T (half a step's slack for a
        // robot's clock); before the first sample, to rest.
        std::size_t next = 0;
        std::vector<double> current(modules, 0.0);
        for (int k = 0; k < steps; ++k) {
            const double start = k * dt;
            while (next < rec.telemetry.size() && rec.telemetry[next].t <= start + dt / 2)
                current = rec.telemetry[next++].commanded;
            p.stepTargets.push_back(current);
        }
        for (const CalibrationSample &s : rec.telemetry)
            p.sampleSteps.push_back(std::min(stepsAt(s.t, dt), steps));
        if (rec.probe.kind == ProbeKind::Gait && rec.poses.size() >= 2) {
            const CalibrationPose &a = rec.poses.front(), &b = rec.poses.back();
            p.hasDisplacement = true;
            p.firstPoseStep = std::min(stepsAt(a.t, dt), steps);
            p.lastPoseStep = std::min(stepsAt(b.t, dt), steps);
            p.recorded = displacementBetween(rec.probe.name, a.x, a.y, a.heading, b.x, b.y);
        }
        m_prepared.push_back(std::move(p));
    }
    m_preparedDt = dt;
    return m_prepared;
}

ReplayResiduals CalibrationReplay::evaluate(const SimConfig &config, const ModuleScales &scales) const
{
    ++m_evaluations;
    const std::vector<PreparedProbe> &probes = prepared(config.dt);
    const auto modules = static_cast<std::size_t>(m_organism.moduleCount());
    ReplayResiduals out;
    std::vector<double> squared(modules, 0.0);
    long long samples = 0;
    double displacementSquared = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
        const PreparedProbe &p = probes[i];
        const ProbeRecording &rec = m_recording.probes[i];
        SteppingSession session(m_organism, config, {}, scales);
        // The simulated angles after each step (index 0: at rest).
        std::vector<std::vector<double>> angles{session.angles()};
        PlantPose first = session.pose(), last = first;
        for (std::size_t k = 0; k < p.stepTargets.size() && session.resets() == 0; ++k) {
            session.step(p.stepTargets[k]);
            angles.push_back(session.angles());
            if (static_cast<int>(k + 1) == p.firstPoseStep)
                first = session.pose();
            if (static_cast<int>(k + 1) == p.lastPoseStep)
                last = session.pose();
        }
        if (session.resets() != 0) {
            ++out.implausible;
            continue;
        }
        for (std::size_t s = 0; s < rec.telemetry.size(); ++s) {
            const std::vector<double> &simulated = angles[static_cast<std::size_t>(p.sampleSteps[s])];
            for (std::size_t m = 0; m < modules; ++m) {
                const double e = simulated[m] - rec.telemetry[s].actual[m];
                squared[m] += e * e;
            }
            ++samples;
        }
        if (p.hasDisplacement) {
            const ProbeDisplacement predicted =
                displacementBetween(rec.probe.name, first.x, first.y, first.heading, last.x, last.y);
            const double ef = predicted.forward - p.recorded.forward, el = predicted.left - p.recorded.left;
            displacementSquared += ef * ef + el * el;
            out.recorded.push_back(p.recorded);
            out.predicted.push_back(predicted);
        }
    }
    double total = 0;
    for (std::size_t m = 0; m < modules; ++m) {
        out.moduleRms.push_back(samples ? std::sqrt(squared[m] / static_cast<double>(samples)) : 0.0);
        total += squared[m];
    }
    out.jointRms = samples ? std::sqrt(total / static_cast<double>(samples * static_cast<long long>(modules))) : 0.0;
    if (!out.recorded.empty())
        out.displacementRms = std::sqrt(displacementSquared / static_cast<double>(out.recorded.size()));
    out.cost = out.jointRms + out.displacementRms / kMetresPerRadian + kImplausibleCost * out.implausible;
    return out;
}

} // namespace loco
