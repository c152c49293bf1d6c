// SPDX-License-Identifier: GPL-3.0-or-later
// loco calibrate against the real loco-robotd over loopback TCP, with its
// tracker as the pose source: a robot whose physics differ from the
// studio's comes back as those physics, the
// file it writes is a physics file every verb takes, a saved recording
// refits to the same values, and a corrupt or foreign recording is
// refused with its place.
#include "../hardware/robotdrunner.h"

#include "calibration/calibrationrecording.h"

#include <QDir>

#include <cmath>

namespace loco::hwtest {
namespace {

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    QFile f(dir.filePath(name));
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return f.fileName();
}

QJsonObject readJson(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(f.readAll()).object() : QJsonObject{};
}

double fitted(const QJsonObject &calibration, const QString &name)
{
    for (const QJsonValue &p : calibration.value(QStringLiteral("parameters")).toArray()) {
        if (p.toObject().value(QStringLiteral("name")).toString() == name)
            return p.toObject().value(QStringLiteral("value")).toDouble();
    }
    ADD_FAILURE() << name.toStdString() << " not fitted";
    return 0;
}

// The quick probes take about 25 s of robot time; the fit of three fields
// runs at most 80 replays of them here (200 by default).
TEST(CalibrateCli, FitsTheGainOfARobotdAndWritesAPhysicsFileEveryVerbTakes)
{
    QTemporaryDir dir;
    const QString profile = writeFile(dir, QStringLiteral("soft.json"),
                                      R"({"name": "soft-slippery", "gain": 3.5, "friction": 0.6})");
    Robotd robot;
    ASSERT_TRUE(robot.start({QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--listen"),
                             QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--engine"), QStringLiteral("ode"),
                             QStringLiteral("--profile"), profile, QStringLiteral("--pose-listen"),
                             QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--allow-reset")}));
    ASSERT_FALSE(robot.poseUrl().isEmpty());
    const QString cal = dir.filePath(QStringLiteral("cal.json"));
    const QString rec = dir.filePath(QStringLiteral("rec.json"));
    const LocoRun run = runLoco({QStringLiteral("calibrate"), QStringLiteral("--to"), robot.url(), QStringLiteral("--out"),
                                 cal, QStringLiteral("--quick"), QStringLiteral("--recording"), rec, QStringLiteral("--json"),
                                 QStringLiteral("--max-evaluations"), QStringLiteral("80"), QStringLiteral("--pose-from"),
                                 robot.poseUrl(), QStringLiteral("--reset")},
                                240000);
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString() << robot.log().toStdString();
    // The robot samples its telemetry on its own clock: no probe lost any.
    EXPECT_FALSE(run.err.contains(QStringLiteral("no telemetry for"))) << run.err.toStdString() << robot.log().toStdString();
    const QJsonObject file = readJson(cal);
    const QJsonObject calibration = file.value(QStringLiteral("calibration")).toObject();
    EXPECT_EQ(QJsonDocument::fromJson(run.out.toUtf8()).object(), calibration);
    EXPECT_EQ(calibration.value(QStringLiteral("robot_id")).toString(), QStringLiteral("loco-robotd"));
    EXPECT_EQ(calibration.value(QStringLiteral("recording_sha256")).toString(), sha256File(rec));
    EXPECT_TRUE(calibration.value(QStringLiteral("poses")).toBool());
    // Tolerance: 5 % of the gain, what the daemon's telemetry timing allows.
    EXPECT_NEAR(file.value(QStringLiteral("gain")).toDouble(), 3.5, 0.175);
    EXPECT_NEAR(fitted(calibration, QStringLiteral("gain")), file.value(QStringLiteral("gain")).toDouble(), 1e-12);
    EXPECT_LT(calibration.value(QStringLiteral("joint_rms_after")).toDouble(),
              0.5 * calibration.value(QStringLiteral("joint_rms_before")).toDouble());
    // With the tracker's poses the whole-body probes' Δx is fitted too:
    // within 1 cm (the tracker's noise is 2 mm), where the defaults miss by
    // more than 2 cm.
    const QJsonArray moves = calibration.value(QStringLiteral("displacements")).toArray();
    ASSERT_EQ(moves.size(), 2);
    for (const QJsonValue &m : moves) {
        const QJsonObject o = m.toObject();
        const double recorded = o.value(QStringLiteral("recorded_dx")).toDouble();
        EXPECT_GT(recorded, 0.1);
        EXPECT_NEAR(o.value(QStringLiteral("predicted_dx_after")).toDouble(), recorded, 0.01);
        EXPECT_GT(std::abs(o.value(QStringLiteral("predicted_dx_before")).toDouble() - recorded), 0.02);
    }
    EXPECT_NE(fitted(calibration, QStringLiteral("friction")), 0.0);

    const QString gait = dir.filePath(QStringLiteral("wave.json"));
    ASSERT_EQ(runLoco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake5.grid"),
                       QStringLiteral("--no-score"), QStringLiteral("-o"), gait})
                  .exitCode,
              0);
    const LocoRun simulated = runLoco({QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"),
                                       QStringLiteral("--gait"), gait, QStringLiteral("--seconds"), QStringLiteral("2"),
                                       QStringLiteral("--sim-config"), cal});
    EXPECT_EQ(simulated.exitCode, 0) << simulated.err.toStdString();

    // The same recording, fitted again offline: the same values to the bit.
    const QString again = dir.filePath(QStringLiteral("again.json"));
    const LocoRun refit = runLoco({QStringLiteral("calibrate"), QStringLiteral("--from-recording"), rec,
                                   QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--out"),
                                   again, QStringLiteral("--max-evaluations"), QStringLiteral("80")},
                                  240000);
    ASSERT_EQ(refit.exitCode, 0) << refit.err.toStdString();
    QJsonObject a = readJson(again), b = file;
    for (const QString &key : {QStringLiteral("gain"), QStringLiteral("max_joint_speed"), QStringLiteral("torque_limit"),
                               QStringLiteral("friction")})
        EXPECT_EQ(a.value(key).toDouble(), b.value(key).toDouble()) << key.toStdString();

    // With a fifth of a second of one probe's telemetry gone, the fit warns
    // where, and still fits.
    auto recording = loadCalibrationRecording(rec);
    ASSERT_TRUE(recording.ok()) << recording.error().toString();
    ProbeRecording &probe = recording->probes.at(1);
    ASSERT_GT(probe.telemetry.size(), 100u);
    probe.telemetry.erase(probe.telemetry.begin() + 50, probe.telemetry.begin() + 70);
    const QString gapped = dir.filePath(QStringLiteral("gapped.json"));
    ASSERT_TRUE(saveCalibrationRecording(*recording, gapped).ok());
    const LocoRun warned = runLoco({QStringLiteral("calibrate"), QStringLiteral("--from-recording"), gapped,
                                    QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--out"),
                                    dir.filePath(QStringLiteral("gapped-cal.json")), QStringLiteral("--max-evaluations"),
                                    QStringLiteral("1")},
                                   240000);
    EXPECT_EQ(warned.exitCode, 0) << warned.err.toStdString();
    EXPECT_TRUE(warned.err.contains(QStringLiteral("warning: probe %1 has no telemetry for 0.2")
                                        .arg(QString::fromStdString(probe.probe.name))))
        << warned.err.toStdString();
}

TEST(CalibrateCli, CorruptOrForeignRecordingIsRefusedWithItsPlace)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("cal.json"));
    const QString corrupt = writeFile(dir, QStringLiteral("corrupt.json"), "{\n  \"format\": \"locostudio-calibration-recording\",\n  \"version\": 1,,\n}\n");
    const LocoRun bad = runLoco({QStringLiteral("calibrate"), QStringLiteral("--from-recording"), corrupt,
                                 QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--out"), out});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.contains(corrupt + QStringLiteral(":3:"))) << bad.err.toStdString();
    EXPECT_TRUE(bad.err.contains(QStringLiteral("malformed JSON"))) << bad.err.toStdString();

    const QString gait = dir.filePath(QStringLiteral("wave.json"));
    ASSERT_EQ(runLoco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake5.grid"),
                       QStringLiteral("--no-score"), QStringLiteral("-o"), gait})
                  .exitCode,
              0);
    const LocoRun foreign = runLoco({QStringLiteral("calibrate"), QStringLiteral("--from-recording"), gait,
                                     QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--out"), out});
    EXPECT_EQ(foreign.exitCode, 2);
    EXPECT_TRUE(foreign.err.contains(QStringLiteral("not a calibration recording"))) << foreign.err.toStdString();
    EXPECT_TRUE(foreign.err.contains(gait + QStringLiteral(":"))) << foreign.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
}

} // namespace
} // namespace loco::hwtest
