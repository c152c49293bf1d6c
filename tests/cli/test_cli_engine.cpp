// SPDX-License-Identifier: GPL-3.0-or-later
// The engine verbs through the real binary: gait, simulate, render, bench.
#include "clirunner.h"

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {
namespace {

using namespace loco::clitest;

QJsonObject parseJson(const Result &run)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(run.out.toUtf8(), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << run.out.toStdString();
    return doc.object();
}

class CliEngine : public ::testing::Test
{
protected:
    QString wave(const QString &robot)
    {
        const QString path = m_dir.filePath(robot + QStringLiteral(".json"));
        const Result run = loco({QStringLiteral("gait"), QStringLiteral("wave"),
                                 QStringLiteral("robots/") + robot + QStringLiteral(".grid"), QStringLiteral("--out"), path});
        EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
        return path;
    }
    QTemporaryDir m_dir;
};

TEST_F(CliEngine, GaitWaveWritesAScoredSineGait)
{
    const Result run = loco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake5.grid"),
                             QStringLiteral("--c"), QStringLiteral("-2"), QStringLiteral("--amplitude"),
                             QStringLiteral("0.5")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject gait = parseJson(run);
    EXPECT_EQ(gait[QStringLiteral("format")].toString(), QStringLiteral("locostudio-gait"));
    EXPECT_EQ(gait[QStringLiteral("organism")][QStringLiteral("hash")].toString(), kSnake5Hash);
    const QJsonObject params = gait[QStringLiteral("cpg")][QStringLiteral("parameters")].toObject();
    EXPECT_EQ(params.size(), 15);
    EXPECT_DOUBLE_EQ(params[QStringLiteral("A3")].toDouble(), 0.5);
    EXPECT_DOUBLE_EQ(params[QStringLiteral("phi1")].toDouble(), 2 * M_PI - M_PI / 2); // π/c·1 wrapped
    EXPECT_GT(gait[QStringLiteral("fitness")].toDouble(), 0.05);
    EXPECT_TRUE(gait[QStringLiteral("provenance")][QStringLiteral("method")].toString().startsWith(QStringLiteral("wave c=-2")));
}

TEST_F(CliEngine, SimulatePrintsFitnessAndSpeed)
{
    const QString gait = wave(QStringLiteral("snake5"));
    const Result text = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait});
    ASSERT_EQ(text.exitCode, 0) << text.err.toStdString();
    for (const char *field : {"fitness", "mean dx", "dheading", "unstable   no", "real time"})
        EXPECT_TRUE(text.out.contains(QLatin1String(field))) << field << "\n" << text.out.toStdString();

    const Result json = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"),
                              gait, QStringLiteral("--json"), QStringLiteral("--seconds"), QStringLiteral("5")});
    ASSERT_EQ(json.exitCode, 0) << json.err.toStdString();
    const QJsonObject out = parseJson(json);
    for (const char *key : {"fitness", "dx", "dheading", "unstable", "realtime_factor", "sim_config"})
        EXPECT_TRUE(out.contains(QLatin1String(key))) << key;
    EXPECT_GT(out[QStringLiteral("dx")].toDouble(), 0.05);
    EXPECT_FALSE(out[QStringLiteral("unstable")].toBool());
    EXPECT_GT(out[QStringLiteral("realtime_factor")].toDouble(), 1.0);
    EXPECT_EQ(out[QStringLiteral("seconds")].toDouble(), 5.0);
}

TEST_F(CliEngine, SimulateIsReproducible)
{
    const QString gait = wave(QStringLiteral("cross"));
    const QStringList args{QStringLiteral("simulate"), QStringLiteral("robots/cross.grid"), QStringLiteral("--gait"), gait,
                           QStringLiteral("--json"), QStringLiteral("--fail"), QStringLiteral("2:stuck=0.3,4:limp")};
    const QJsonObject a = parseJson(loco(args)), b = parseJson(loco(args));
    EXPECT_EQ(a[QStringLiteral("fitness")].toDouble(), b[QStringLiteral("fitness")].toDouble());
    EXPECT_EQ(a[QStringLiteral("failures")].toString(), QStringLiteral("2:stuck=0.29999999999999999,4:limp"));
}

TEST_F(CliEngine, SimulateWritesTheTrajectory)
{
    const QString gait = wave(QStringLiteral("snake3"));
    const QString csv = m_dir.filePath(QStringLiteral("t.csv"));
    const Result run = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--gait"),
                             gait, QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--trajectory"), csv});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> rows = file.readAll().split('\n');
    EXPECT_TRUE(rows.front().startsWith("time,body1_x"));
    EXPECT_EQ(rows.size(), 1 + 200 + 1); // header, 2 s at dt 0.01, final empty
}

TEST_F(CliEngine, GaitForAnotherRobotIsRefused)
{
    const QString gait = wave(QStringLiteral("snake5"));
    const Result run = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"), gait});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.startsWith(gait + QStringLiteral(": this gait was made for robot 'snake5'"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("not for 'snake4'"))) << run.err.toStdString();
}

TEST_F(CliEngine, CorruptGaitNamesLineAndColumn)
{
    const QString gait = writeTemp(m_dir, QStringLiteral("bad.json"), "{\n  \"format\": \"locostudio-gait\",\n  oops\n}\n");
    const Result run = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.startsWith(gait + QStringLiteral(":3:"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("malformed JSON"))) << run.err.toStdString();
}

TEST_F(CliEngine, BadFailureScenarioIsAUsageError)
{
    const QString gait = wave(QStringLiteral("snake5"));
    const Result run = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"),
                             gait, QStringLiteral("--fail"), QStringLiteral("2:stuck,7:limp")});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.err.trimmed(), QStringLiteral("--fail:9: module 7 does not exist (the robot has 5 modules)"));
}

TEST_F(CliEngine, RenderWritesPngFramesShowingTheRobot)
{
    const QString gait = wave(QStringLiteral("snake5"));
    const QString out = m_dir.filePath(QStringLiteral("frames"));
    const Result run = loco({QStringLiteral("render"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait,
                             QStringLiteral("--seconds"), QStringLiteral("1"), QStringLiteral("--fps"), QStringLiteral("5"),
                             QStringLiteral("--width"), QStringLiteral("160"), QStringLiteral("--height"),
                             QStringLiteral("120"), QStringLiteral("--out"), out});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QStringList frames = QDir(out).entryList({QStringLiteral("frame-*.png")}, QDir::Files, QDir::Name);
    ASSERT_EQ(frames.size(), 5);
    const QImage image(QDir(out).filePath(frames.front()));
    ASSERT_EQ(image.size(), QSize(160, 120));
    // The centre shows the robot, not only sky and ground greys.
    int coloured = 0;
    for (int y = 30; y < 90; ++y)
        for (int x = 40; x < 120; ++x) {
            const QColor c = image.pixelColor(x, y);
            coloured += std::max({c.red(), c.green(), c.blue()}) - std::min({c.red(), c.green(), c.blue()}) > 40 ? 1 : 0;
        }
    EXPECT_GT(coloured, 300);
}

TEST_F(CliEngine, BenchQuickReportsEveryRobot)
{
    // The quick variant of the benchmark: checks the report, not the speed.
    const Result run = loco({QStringLiteral("bench"), QStringLiteral("sim"), QStringLiteral("--quick"), QStringLiteral("--json")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject out = parseJson(run);
    const QJsonArray robots = out[QStringLiteral("robots")].toArray();
    EXPECT_EQ(robots.size(), 2 * robotFiles().size()) << "each robot on the reference and the fast path";
    for (const QJsonValue &r : robots) {
        const QJsonObject robot = r.toObject();
        EXPECT_FALSE(robot[QStringLiteral("name")].toString().isEmpty());
        const bool fast = robot[QStringLiteral("path")].toString() == QLatin1String("fast");
        EXPECT_EQ(robot[QStringLiteral("solver")].toString(), fast ? QStringLiteral("quickstep(20)") : QStringLiteral("step"));
        EXPECT_EQ(robot.contains(QStringLiteral("speed_vs_reference")), fast);
        EXPECT_GT(robot[QStringLiteral("profile")].toObject()[QStringLiteral("rows_per_step")].toDouble(), 0.0);
        for (const char *key : {"steps_per_second", "realtime_factor", "overhead_vs_bare_ode", "speedup_2_threads"})
            EXPECT_GT(robot[QLatin1String(key)].toDouble(), 0.0) << key;
        EXPECT_TRUE(robot[QStringLiteral("bare_replay_identical")].toBool()) << robot[QStringLiteral("name")].toString().toStdString();
    }
    EXPECT_GT(out[QStringLiteral("render_fps_640x480")].toDouble(), 0.0);
}

} // namespace
} // namespace loco
