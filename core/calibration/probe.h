// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace loco {

// What a calibration probe excites (docs/calibration.md, "Probes").
enum class ProbeKind { Step, Chirp, Gait };

const char *probeKindName(ProbeKind kind);

// One calibration motion: a target angle per module at every stream period,
// sent to the robot as setpoints. `module` is the one that moves in a step
// or chirp (0-based; the others are held at 0), −1 for a whole-body gait.
struct Probe
{
    std::string name;       // "step-2", "chirp-0", "gait-1": unique in a set
    ProbeKind kind = ProbeKind::Step;
    int module = -1;
    double period = 0.01;   // s between setpoints
    std::vector<std::vector<double>> targets; // [sample][module], rad

    double duration() const { return period * static_cast<double>(targets.size()); }
    bool operator==(const Probe &) const = default;
};

} // namespace loco
