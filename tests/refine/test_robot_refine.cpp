// SPDX-License-Identifier: GPL-3.0-or-later
// loco refine on a robot: the real loco-robotd (MuJoCo engine, reset
// requests, its tracker) and the real loco over loopback TCP, each trial
// through the TrialRunner, improving a detuned gait.
#include "../hardware/robotdrunner.h"

#include <QDir>

using namespace loco::hwtest;

namespace {

QJsonObject readJson(const QString &path)
{
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return QJsonDocument::fromJson(file.readAll()).object();
}

// The reference snake5 gait with its amplitudes halved.
QString halvedSnake5(const QTemporaryDir &dir)
{
    QJsonObject gait = readJson(kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json"));
    QJsonObject cpg = gait.value(QStringLiteral("cpg")).toObject();
    QJsonObject parameters = cpg.value(QStringLiteral("parameters")).toObject();
    for (const QString &key : parameters.keys())
        if (key.startsWith(QLatin1Char('A')))
            parameters[key] = parameters.value(key).toDouble() * 0.5;
    cpg[QStringLiteral("parameters")] = parameters;
    gait[QStringLiteral("cpg")] = cpg;
    const QString path = dir.filePath(QStringLiteral("half.json"));
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(gait).toJson());
    return path;
}

} // namespace

TEST(RobotRefine, ImprovesAHalvedGaitOnTheMujocoRobotThroughTrialsWithResets)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"),
                              QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--engine"),
                              QStringLiteral("mujoco"), QStringLiteral("--allow-reset"), QStringLiteral("--tracker")}));
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("refined.json"));
    const int trials = 8;
    const LocoRun run = runLoco({QStringLiteral("refine"), halvedSnake5(dir), QStringLiteral("--to"), robotd.url(),
                                 QStringLiteral("--pose-from"), robotd.poseUrl(), QStringLiteral("--reset"),
                                 QStringLiteral("--trials"), QString::number(trials), QStringLiteral("--seconds"),
                                 QStringLiteral("3"), QStringLiteral("--out"), out, QStringLiteral("--json")},
                                120000);
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString() << robotd.log().toStdString();
    const QJsonObject summary = QJsonDocument::fromJson(run.out.toUtf8()).object();
    const QJsonArray fitness = summary.value(QStringLiteral("fitness")).toArray();
    ASSERT_EQ(fitness.size(), trials);
    const double start = fitness.at(0).toDouble();
    EXPECT_GT(start, 0.1) << "the halved gait still crawls on the robot";
    // The emulator's noise-free trials gain +0.3 here in 8; the tracker's
    // noise (2 mm, 0.3°) is worth a few hundredths.
    EXPECT_GT(summary.value(QStringLiteral("best_fitness")).toDouble(), start + 0.1);

    const QJsonObject block = readJson(out).value(QStringLiteral("refinement")).toObject();
    EXPECT_EQ(block.value(QStringLiteral("robot")).toString(), robotd.url());
    EXPECT_EQ(block.value(QStringLiteral("trials")).toArray().size(), trials);
    QFile record(out + QStringLiteral(".record.jsonl"));
    ASSERT_TRUE(record.open(QIODevice::ReadOnly));
    EXPECT_EQ(record.readAll().count('\n'), 1 + trials) << "the header and one line per trial";
}
