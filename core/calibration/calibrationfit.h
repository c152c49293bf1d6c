// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibrationrecording.h"
#include "calibrationreplay.h"
#include "organism/organism.h"
#include "result.h"
#include "sim/simconfig.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace loco {

// The optimisers compared in docs/calibration.md ("Optimiser").
enum class FitMethod { Bobyqa, Sbplx, Cmaes };
const char *fitMethodName(FitMethod method);
std::optional<FitMethod> fitMethodFromName(const std::string &name);

struct FitSettings
{
    // SimConfig fields by their file keys; empty: calibrationParameters().
    std::vector<std::string> parameters;
    // Sbplx reached the lowest cost of the three (docs/calibration.md, "Optimiser").
    FitMethod method = FitMethod::Sbplx;
    int maxEvaluations = 200;
    std::uint64_t seed = 1;   // CMA-ES only; BOBYQA and Sbplx draw nothing
};

// The fields a fit of `recording` adjusts by default (docs/calibration.md,
// "Sensitivity"): gain, max_joint_speed, torque_limit, and friction when
// the recording has poses (joint angles alone hardly see it). Module mass
// trades off against the torque limit in every probe; it is weighed, not fitted.
std::vector<std::string> calibrationParameters(const CalibrationRecording &recording);

// One fitted field.
struct FittedParameter
{
    std::string name;
    double before = 0;     // the base config's value
    double value = 0;      // fitted
    // How well the recording determines it: the values within +5 % of the
    // fitted cost (+ 1 mrad) along this field alone, scanned outwards in
    // ln(value) (docs/calibration.md, "Determination").
    double low = 0;
    double high = 0;
};

struct CalibrationFit
{
    SimConfig before;
    SimConfig after;
    std::vector<FittedParameter> parameters;
    ReplayResiduals residualsBefore;
    ReplayResiduals residualsAfter;
    FitMethod method = FitMethod::Bobyqa;
    long long simulations = 0; // replays of the whole recording, the determination included
};

// What the fit is doing, for a progress bar: returning false cancels.
struct FitProgress
{
    int evaluations = 0;
    int maxEvaluations = 0;
    double bestCost = 0;
};

// Fits `base`'s parameters to the recording: minimises the replay cost
// over ln(value / base value) within [¼, 4] × base and the field's range
// (no pull towards `base`: docs/calibration.md, "Cost", says why).
// Bit-identical for the same recording, base and settings. Errors: a
// recording of another module count, an unknown or integer field, a base
// config the simulator refuses, a cancel.
Result<CalibrationFit> fitCalibration(const Organism &organism, const CalibrationRecording &recording,
                                      const SimConfig &base, const FitSettings &settings,
                                      const std::function<bool(const FitProgress &)> &progress = {});

// One row of the sensitivity table: the cost change when one field or one
// module's scale is 20 % lower and higher than in `base`, against a
// recording (docs/calibration.md, "Sensitivity").
struct SensitivityRow
{
    std::string name; // a SimConfig key, or "gain_scale[2]", "torque_scale[0]", "mass_scale[4]"
    double costLower = 0;
    double costHigher = 0;
};
std::vector<SensitivityRow> calibrationSensitivity(const Organism &organism, const CalibrationRecording &recording,
                                                   const SimConfig &base);

} // namespace loco
