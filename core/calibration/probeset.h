// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "probe.h"

#include <vector>

namespace loco {

// How long a probe set runs. Full is what `loco calibrate` sends (87 s
// with rests on a five-module snake); Quick keeps every kind of probe but
// shortens them and chirps one module only, for tests.
enum class ProbeLength { Full, Quick };

// The calibration probes for a robot of `moduleCount` modules at a stream
// period of `period` s (docs/calibration.md): per module a step
// 0 → +0.6 → −0.6 → 0 rad, per module a chirp of 0.5 rad sweeping
// 0.2–2 Hz, then whole-body travelling sine waves. Pure: the same
// arguments give the same targets bit for bit.
std::vector<Probe> calibrationProbes(int moduleCount, double period, ProbeLength length = ProbeLength::Full);

} // namespace loco
