// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration probes and the recording file: what goes out is what was
// planned, what is saved comes back bit for bit, and a corrupt or foreign
// file is refused with its line and column.
#include "calibration/calibrationrecording.h"
#include "calibration/plantrecorder.h"
#include "calibration/probeset.h"
#include "sim/steppingsession.h"

#include "../support/simtestsupport.h"

#include <cmath>

namespace loco {
namespace {

using test::robot;

TEST(CalibrationProbes, StepsMoveOneModuleAndEndAtRest)
{
    const std::vector<Probe> probes = calibrationProbes(5, 0.01);
    int steps = 0, chirps = 0, gaits = 0;
    for (const Probe &p : probes) {
        ASSERT_FALSE(p.targets.empty()) << p.name;
        for (double t : p.targets.front())
            EXPECT_NEAR(t, 0.0, 1e-12) << p.name;
        if (p.kind == ProbeKind::Gait) {
            ++gaits;
            continue;
        }
        (p.kind == ProbeKind::Step ? steps : chirps) += 1;
        for (double t : p.targets.back())
            EXPECT_NEAR(t, 0.0, 0.02) << p.name;
        double peak = 0;
        for (const auto &row : p.targets) {
            for (int m = 0; m < 5; ++m) {
                if (m != p.module) {
                    EXPECT_EQ(row[static_cast<std::size_t>(m)], 0.0) << p.name;
                }
            }
            peak = std::max(peak, std::abs(row[static_cast<std::size_t>(p.module)]));
        }
        EXPECT_NEAR(peak, p.kind == ProbeKind::Step ? 0.6 : 0.5, 0.01) << p.name;
    }
    EXPECT_EQ(steps, 5);
    EXPECT_EQ(chirps, 5);
    EXPECT_EQ(gaits, 3);
    EXPECT_EQ(calibrationProbes(5, 0.01), probes);
    EXPECT_LT(calibrationProbes(5, 0.01, ProbeLength::Quick).size(), probes.size());
}

CalibrationRecording quickRecording()
{
    const Organism snake = robot("snake3");
    SteppingSession plant(snake, SimConfig{});
    return recordFromPlant(plant, snake, calibrationProbes(3, 0.01, ProbeLength::Quick), "plant:ode");
}

TEST(CalibrationRecording, RoundTripsBitForBit)
{
    const CalibrationRecording r = quickRecording();
    ASSERT_FALSE(r.probes.empty());
    EXPECT_TRUE(r.hasPoses());
    EXPECT_EQ(r.organismHash, robot("snake3").contentHash());
    const auto back = parseCalibrationRecording(calibrationRecordingToJson(r), "rec.json", r.organismHash);
    ASSERT_TRUE(back.ok()) << back.error().toString();
    EXPECT_EQ(*back, r);
    EXPECT_EQ(calibrationRecordingHash(*back), calibrationRecordingHash(r));
}

// The text of a small recording, written out so that errors have lines.
QByteArray smallRecording(const QByteArray &telemetryRow = "[0.01, 0, 0, 0, 0.1, 0.2, 0.3]",
                          const QByteArray &format = "locostudio-calibration-recording")
{
    return "{\n"
           "  \"format\": \"" + format + "\",\n"
           "  \"version\": 1,\n"
           "  \"robot_id\": \"r1\", \"firmware\": \"f\", \"organism\": \"snake3\",\n"
           "  \"organism_hash\": \"abc\",\n"
           "  \"module_count\": 3, \"date\": \"2026-12-24T12:00:00Z\", \"source\": \"plant:ode\",\n"
           "  \"probes\": [\n"
           "    {\"name\": \"step-0\", \"kind\": \"step\", \"module\": 0, \"period\": 0.01,\n"
           "     \"targets\": [[0, 0, 0]],\n"
           "     \"telemetry\": [" + telemetryRow + "]}\n"
           "  ]\n"
           "}\n";
}

TEST(CalibrationRecording, SmallFileParses)
{
    const auto r = parseCalibrationRecording(smallRecording(), "rec.json");
    ASSERT_TRUE(r.ok()) << r.error().toString();
    EXPECT_EQ(r->robotId, "r1");
    ASSERT_EQ(r->probes.size(), 1u);
    EXPECT_EQ(r->probes[0].telemetry[0].actual, (std::vector<double>{0.1, 0.2, 0.3}));
}

// A recording made at the robot's rate has no gap; one with samples
// missing names the probe, where and how long.
TEST(CalibrationRecording, GapsInTheTelemetryAreFoundWithTheirProbe)
{
    CalibrationRecording r = quickRecording();
    EXPECT_TRUE(telemetryGaps(r).empty());
    ProbeRecording &probe = r.probes.at(2);
    ASSERT_GT(probe.telemetry.size(), 60u);
    const double from = probe.telemetry[39].t, to = probe.telemetry[52].t;
    probe.telemetry.erase(probe.telemetry.begin() + 40, probe.telemetry.begin() + 52);
    const std::vector<TelemetryGap> gaps = telemetryGaps(r);
    ASSERT_EQ(gaps.size(), 1u);
    EXPECT_EQ(gaps[0].probe, probe.probe.name);
    EXPECT_DOUBLE_EQ(gaps[0].from, from);
    EXPECT_DOUBLE_EQ(gaps[0].seconds, to - from);
    EXPECT_TRUE(telemetryGaps(r, to - from).empty());
}

TEST(CalibrationRecording, CorruptFileGivesTheLineAndColumn)
{
    QByteArray text = smallRecording();
    text.truncate(text.indexOf("\"probes\"") + 12);
    const auto r = parseCalibrationRecording(text, "rec.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().file, "rec.json");
    EXPECT_GE(r.error().line, 7);
    EXPECT_NE(r.error().message.find("malformed JSON"), std::string::npos);
}

TEST(CalibrationRecording, ShortTelemetryRowIsLocatedAtItsProbe)
{
    const auto r = parseCalibrationRecording(smallRecording("[0.01, 0, 0, 0, 0.1]"), "rec.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().line, 10);
    EXPECT_EQ(r.error().column, 6);
    EXPECT_NE(r.error().message.find("probes[0]: telemetry row 0: expected 7 numbers"), std::string::npos)
        << r.error().message;
}

TEST(CalibrationRecording, ForeignFilesAreRefusedAtTheirKey)
{
    const auto gait = parseCalibrationRecording(smallRecording({}, "locostudio-gait"), "gait.json");
    ASSERT_FALSE(gait.ok());
    EXPECT_EQ(gait.error().line, 2);
    EXPECT_EQ(gait.error().column, 3);
    EXPECT_NE(gait.error().message.find("not a calibration recording"), std::string::npos);

    const auto other = parseCalibrationRecording(smallRecording(), "rec.json", robot("snake3").contentHash());
    ASSERT_FALSE(other.ok());
    EXPECT_EQ(other.error().line, 5);
    EXPECT_NE(other.error().message.find("another organism"), std::string::npos) << other.error().message;

    QByteArray newer = smallRecording();
    newer.replace("\"version\": 1", "\"version\": 7");
    const auto future = parseCalibrationRecording(newer, "rec.json");
    ASSERT_FALSE(future.ok());
    EXPECT_EQ(future.error().line, 3);
    EXPECT_NE(future.error().message.find("newer"), std::string::npos);
}

} // namespace
} // namespace loco
