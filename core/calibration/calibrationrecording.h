// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "probe.h"
#include "result.h"

#include <QByteArray>
#include <QString>

#include <string>
#include <vector>

namespace loco {

// One telemetry sample of a probe: per module the angle the robot measured
// `t` s after the probe began and the angle it steered to from then on
// (after its clamp and slew limit), both rad.
struct CalibrationSample
{
    double t = 0;
    std::vector<double> commanded;
    std::vector<double> actual;
    bool operator==(const CalibrationSample &) const = default;
};

// Where a pose source saw the robot: s since the probe began, m, m, rad.
struct CalibrationPose
{
    double t = 0;
    double x = 0;
    double y = 0;
    double heading = 0;
    bool operator==(const CalibrationPose &) const = default;
};

// What one probe sent and what came back.
struct ProbeRecording
{
    Probe probe;
    std::vector<CalibrationSample> telemetry;
    std::vector<CalibrationPose> poses; // empty without a pose source
    bool operator==(const ProbeRecording &) const = default;
};

// Everything a calibration fit needs of one robot, and what made it
// (docs/calibration.md, "Recording file"): the robot's hello, the organism,
// when and from where, then per probe the setpoints, telemetry and poses.
struct CalibrationRecording
{
    static constexpr int kVersion = 1;
    int version = kVersion;
    std::string robotId;
    std::string firmware;
    std::string organismName;
    std::string organismHash; // Organism::contentHash()
    int moduleCount = 0;
    std::string date;         // ISO 8601, UTC
    std::string source;       // "tcp://127.0.0.1:4000", "plant:ode"
    std::vector<ProbeRecording> probes;

    bool hasPoses() const;
    bool operator==(const CalibrationRecording &) const = default;
};

// A stretch of a probe without telemetry: frames lost on the link, or a
// robot that fell behind its own clock. A replay holds the last command
// over it, so a long one biases the fit.
struct TelemetryGap
{
    std::string probe;
    double from = 0;    // s into the probe, the last sample before it
    double seconds = 0; // to the next sample
};
// Half a tenth of a second: five samples at the robot's highest rate.
inline constexpr double kTelemetryGapWarning = 0.05;
// Every gap between two samples of a probe longer than `longerThan` s.
std::vector<TelemetryGap> telemetryGaps(const CalibrationRecording &recording,
                                        double longerThan = kTelemetryGapWarning);

// The recording as its file holds it; doubles round-trip exactly, so a fit
// of a saved and reloaded recording is bit-identical to the fit of the
// original.
QByteArray calibrationRecordingToJson(const CalibrationRecording &recording);
// Every error names `file` and the line and column of the fault: malformed
// JSON, another kind of file, a newer version, a missing or mistyped key,
// a probe whose rows do not fit the module count, and, when
// `expectedOrganismHash` is given, a recording of another organism.
Result<CalibrationRecording> parseCalibrationRecording(const QByteArray &json, const std::string &file,
                                                       const std::string &expectedOrganismHash = {});
Result<CalibrationRecording> loadCalibrationRecording(const QString &path, const std::string &expectedOrganismHash = {});
Result<void> saveCalibrationRecording(const CalibrationRecording &recording, const QString &path);
// SHA-256 of the file's bytes as calibrationRecordingToJson writes them, hex.
std::string calibrationRecordingHash(const CalibrationRecording &recording);

} // namespace loco
