// SPDX-License-Identifier: GPL-3.0-or-later
// loco trial end to end: the real loco against the real loco-robotd with its
// tracker and --allow-reset (ODE engine, no profile, snake5), over loopback.
#include "../hardware/robotdrunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTcpServer>

#include <cmath>

using namespace loco;
using namespace loco::hwtest;

namespace {

const QString kGait = kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json");

bool startRobot(Robotd &robotd, QStringList extra = {})
{
    return robotd.start(QStringList{QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"),
                                    QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--tracker"),
                                    QStringLiteral("--allow-reset")} +
                        extra);
}

QJsonObject trialJson(const QString &url, QStringList extra = {})
{
    const LocoRun r = runLoco(QStringList{QStringLiteral("trial"), kGait, QStringLiteral("--to"), url, QStringLiteral("--seconds"),
                                          QStringLiteral("3"), QStringLiteral("--reset"), QStringLiteral("--json")} +
                                  extra,
                              60000);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return QJsonDocument::fromJson(r.out.toUtf8()).object();
}

} // namespace

// On the ODE engine without a profile the robot is the studio's simulator
// stepped in real time, so the robot's dx must come out as predicted. 10 %:
// the tracker's 2 mm noise at both ends is 2.8 mm sd on dx (2.4 % of the
// 0.12 m walked), and the real-time loop may drop or delay a step around
// the start; ten trials in a row measured ratios of 0.98–1.02
// (docs/pose-source.md). A broken
// measurement (wrong window, wrong sign, metres for module lengths) or a
// prediction of other physics or seconds is far outside.
TEST(CliTrial, RobotBesidePredictedOnTheOdeEngine)
{
    Robotd robotd;
    ASSERT_TRUE(startRobot(robotd));
    const QJsonObject out = trialJson(robotd.url(), {QStringLiteral("--pose-from"), robotd.poseUrl()});
    ASSERT_FALSE(out.isEmpty());
    const QJsonObject robot = out.value(QStringLiteral("robot")).toObject();
    const QJsonObject predicted = out.value(QStringLiteral("predicted")).toObject();
    for (const char *key : {"dx", "dy", "dheading", "fitness"}) {
        EXPECT_TRUE(robot.value(QLatin1String(key)).isDouble()) << key;
        EXPECT_TRUE(predicted.value(QLatin1String(key)).isDouble()) << key;
    }
    const double robotDx = robot.value(QStringLiteral("dx")).toDouble();
    const double predictedDx = predicted.value(QStringLiteral("dx")).toDouble();
    EXPECT_GT(predictedDx, 0.1); // the snake5 reference gait walks 0.12 m in 3 s
    EXPECT_NEAR(robotDx, predictedDx, 0.1 * predictedDx);
    EXPECT_NEAR(out.value(QStringLiteral("ratio")).toDouble(), robotDx / predictedDx, 1e-9);
    // Fitness in module lengths (0.1 m): forward, a = 1, b = 2.
    EXPECT_NEAR(robot.value(QStringLiteral("fitness")).toDouble(),
                robotDx / 0.1 - 2 * std::fabs(robot.value(QStringLiteral("dheading")).toDouble()), 1e-9);
    // What made it.
    EXPECT_EQ(out.value(QStringLiteral("robot_id")).toString(), QStringLiteral("loco-robotd"));
    EXPECT_TRUE(out.value(QStringLiteral("firmware")).toString().contains(QLatin1String("engine ode, profile none")));
    EXPECT_EQ(out.value(QStringLiteral("gait_hash")).toString(), sha256File(kGait));
    EXPECT_EQ(out.value(QStringLiteral("pose_source")).toString(), robotd.poseUrl());
    EXPECT_EQ(out.value(QStringLiteral("seconds")).toDouble(), 3.0);
    EXPECT_GE(out.value(QStringLiteral("pose_samples")).toDouble(), 148);
    EXPECT_EQ(out.value(QStringLiteral("put_back")).toString(), QStringLiteral("reset-request"));
    EXPECT_TRUE(out.value(QStringLiteral("sim_config")).toObject().contains(QStringLiteral("friction")));

    // The same physics as the prediction: --sim-config changes the
    // prediction, not the robot (with a fifth of the servo gain the
    // simulated snake walks half as far).
    QTemporaryDir dir;
    QFile config(dir.filePath(QStringLiteral("weak.json")));
    ASSERT_TRUE(config.open(QIODevice::WriteOnly));
    config.write("{\"gain\": 1}\n");
    config.close();
    const QJsonObject weak = trialJson(robotd.url(), {QStringLiteral("--sim-config"), config.fileName(),
                                                          QStringLiteral("--pose-from"), robotd.poseUrl()});
    ASSERT_FALSE(weak.isEmpty());
    EXPECT_FALSE(weak.value(QStringLiteral("uploaded")).toBool()); // the robot holds it already
    EXPECT_EQ(weak.value(QStringLiteral("sim_config")).toObject().value(QStringLiteral("gain")).toDouble(), 1.0);
    const double weakDx = weak.value(QStringLiteral("predicted")).toObject().value(QStringLiteral("dx")).toDouble();
    EXPECT_LT(weakDx, 0.7 * predictedDx) << "gain 1 predicted " << weakDx;
    EXPECT_NEAR(weak.value(QStringLiteral("robot")).toObject().value(QStringLiteral("dx")).toDouble(), predictedDx,
                0.1 * predictedDx);
}

TEST(CliTrial, WithoutResetOrTerminalItIsAnError)
{
    Robotd robotd;
    ASSERT_TRUE(startRobot(robotd));
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), robotd.url()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QLatin1String("no terminal to confirm"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QLatin1String("--reset"))) << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty());
}

TEST(CliTrial, BadPoseSourceIsBadInput)
{
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), QStringLiteral("tcp://127.0.0.1:1"),
                               QStringLiteral("--reset"), QStringLiteral("--pose-from"), QStringLiteral("camera:3")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QLatin1String("--pose-from 'camera:3'"))) << r.err.toStdString();
}

TEST(CliTrial, NoTrackerThereIsARuntimeFailureNamingIt)
{
    Robotd robotd;
    ASSERT_TRUE(startRobot(robotd));
    QTcpServer probe; // a port nobody listens on once closed
    ASSERT_TRUE(probe.listen(QHostAddress::LocalHost, 0));
    const QString dead = QStringLiteral("tcp://127.0.0.1:%1").arg(probe.serverPort());
    probe.close();
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), robotd.url(), QStringLiteral("--reset"),
                               QStringLiteral("--pose-from"), dead, QStringLiteral("--seconds"), QStringLiteral("1")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(dead)) << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty());
}

// Without --pose-from, loco trial looks beside the link (port + 1), where
// loco-robotd --tracker publishes: one rule on both sides.
TEST(CliTrial, FindsTheTrackerBesideTheLink)
{
    // Two neighbouring free ports, found by binding them (a few tries).
    quint16 port = 0;
    for (int attempt = 0; attempt < 20 && port == 0; ++attempt) {
        QTcpServer a, b;
        if (a.listen(QHostAddress::LocalHost, 0) && a.serverPort() < 65535 &&
            b.listen(QHostAddress::LocalHost, quint16(a.serverPort() + 1)))
            port = a.serverPort();
    }
    ASSERT_NE(port, 0);
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"),
                              QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:%1").arg(port),
                              QStringLiteral("--tracker"), QStringLiteral("--allow-reset")}));
    EXPECT_EQ(robotd.poseUrl(), QStringLiteral("tcp://127.0.0.1:%1").arg(port + 1));
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), robotd.url(), QStringLiteral("--reset"),
                               QStringLiteral("--seconds"), QStringLiteral("1")},
                              60000);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("samples from tcp://127.0.0.1:%1").arg(port + 1))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QLatin1String("ratio "))) << r.out.toStdString();
}

// --time-scale: robot time runs faster than wall time, the physics and so
// the measured distance stay the robot's, the hello names it, and the
// studio's heartbeats (every 0.2 s of wall time, 2 s of robot time at 10x)
// keep its lease: an unscaled 1 s watchdog would stop this 20 s trial.
TEST(CliTrial, TimeScaleKeepsTheDistanceAndTheLease)
{
    Robotd robotd;
    ASSERT_TRUE(startRobot(robotd, {QStringLiteral("--time-scale"), QStringLiteral("10")}));
    const QJsonObject info = robotInfo(robotd.url());
    EXPECT_TRUE(info.value(QStringLiteral("firmware")).toString().contains(QLatin1String("time scale 10")))
        << info.value(QStringLiteral("firmware")).toString().toStdString();
    EXPECT_EQ(info.value(QStringLiteral("heartbeat_timeout_ms")).toDouble(), 10000.0);
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), robotd.url(), QStringLiteral("--pose-from"),
                               robotd.poseUrl(), QStringLiteral("--seconds"), QStringLiteral("20"), QStringLiteral("--reset"),
                               QStringLiteral("--json")},
                              60000);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject out = QJsonDocument::fromJson(r.out.toUtf8()).object();
    const double robotDx = out.value(QStringLiteral("robot")).toObject().value(QStringLiteral("dx")).toDouble();
    const double predictedDx = out.value(QStringLiteral("predicted")).toObject().value(QStringLiteral("dx")).toDouble();
    EXPECT_GT(predictedDx, 0.5);
    EXPECT_NEAR(robotDx, predictedDx, 0.1 * predictedDx);
    EXPECT_GE(out.value(QStringLiteral("pose_samples")).toDouble(), 20 * 50 - 2); // 50 Hz of robot time
}

TEST(CliTrial, TimeScaleOutOfRangeIsRefused)
{
    const testsupport::ProcessRun run = testsupport::runBounded(
        QStringLiteral(LOCO_ROBOTD),
        {QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"), QStringLiteral("--no-key"),
         QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--time-scale"), QStringLiteral("0.5")},
        10000, kSourceDir);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(QString::fromUtf8(run.err).contains(QLatin1String("--time-scale expects a factor in [1, 20]")))
        << run.err.toStdString();
}

// --window measures stretches of the same trial with the same interpolation
// as the whole: two halves add up to the whole run (the tracker's pose at
// the cut is shared), and a module that sticks mid-run (--fail-at, robot
// time from the start) shows in "diagnosed" as the robot's telemetry told it.
TEST(CliTrial, WindowsSplitTheRunAndTheRobotsDiagnosisIsListed)
{
    Robotd robotd;
    ASSERT_TRUE(startRobot(robotd, {QStringLiteral("--fail-at"), QStringLiteral("1:3:stuck=0")}));
    const QJsonObject out = trialJson(robotd.url(), {QStringLiteral("--pose-from"), robotd.poseUrl(), QStringLiteral("--window"),
                                                     QStringLiteral("0:1.5"), QStringLiteral("--window"), QStringLiteral("1.5:3")});
    ASSERT_FALSE(out.isEmpty());
    const QJsonArray windows = out.value(QStringLiteral("windows")).toArray();
    ASSERT_EQ(windows.size(), 2);
    const QJsonObject first = windows[0].toObject();
    const QJsonObject second = windows[1].toObject();
    EXPECT_EQ(first.value(QStringLiteral("from")).toDouble(), 0.0);
    EXPECT_EQ(second.value(QStringLiteral("to")).toDouble(), 3.0);
    ASSERT_TRUE(first.value(QStringLiteral("dx")).isDouble()) << first.value(QStringLiteral("error")).toString().toStdString();
    ASSERT_TRUE(second.value(QStringLiteral("dx")).isDouble());
    EXPECT_NEAR(first.value(QStringLiteral("dx")).toDouble() + second.value(QStringLiteral("dx")).toDouble(),
                out.value(QStringLiteral("robot")).toObject().value(QStringLiteral("dx")).toDouble(), 1e-9);
    EXPECT_GT(first.value(QStringLiteral("samples")).toDouble(), 50);

    const QJsonArray diagnosed = out.value(QStringLiteral("diagnosed")).toArray();
    ASSERT_FALSE(diagnosed.isEmpty()) << "module 3 stuck from 1 s was not diagnosed within the 3 s run";
    const QJsonObject d = diagnosed[0].toObject();
    EXPECT_EQ(d.value(QStringLiteral("module")).toInt(), 3);
    EXPECT_EQ(d.value(QStringLiteral("fault")).toString(), QStringLiteral("stuck"));
    EXPECT_GT(d.value(QStringLiteral("t")).toDouble(), 1.0);
    EXPECT_LT(d.value(QStringLiteral("t")).toDouble(), 3.0);
}

TEST(CliTrial, AWindowOutsideTheRunIsBadInput)
{
    const LocoRun r = runLoco({QStringLiteral("trial"), kGait, QStringLiteral("--to"), QStringLiteral("tcp://127.0.0.1:1"),
                               QStringLiteral("--reset"), QStringLiteral("--seconds"), QStringLiteral("3"),
                               QStringLiteral("--window"), QStringLiteral("2:5")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QLatin1String("--window '2:5'"))) << r.err.toStdString();
}
