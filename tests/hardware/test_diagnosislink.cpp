// SPDX-License-Identifier: GPL-3.0-or-later
// The robot's own diagnosis through the real loco-robotd: a module breaks
// mid-walk (--fail-at), the robot diagnoses it from its angles and says so
// in telemetry (fault code, message 0x42), and loco telemetry prints it.
#include "robotdrunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <cmath>
#include <numbers>

namespace loco::hwtest {
namespace {

const QString kTo = QStringLiteral("--to");

// snake5's reference gait with module 3's phase set so that its command
// leaves 0 at 2 s of the motion: a module stuck at 0 from then on has to
// show it at once (stuck at 0 while asked for 0 looks like health).
QString gaitLeavingZeroAt(const QTemporaryDir &dir, double seconds)
{
    QFile in(kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json"));
    EXPECT_TRUE(in.open(QIODevice::ReadOnly));
    QJsonObject gait = QJsonDocument::fromJson(in.readAll()).object();
    QJsonObject cpg = gait.value(QStringLiteral("cpg")).toObject();
    QJsonObject parameters = cpg.value(QStringLiteral("parameters")).toObject();
    const double f = parameters.value(QStringLiteral("f3")).toDouble();
    const double phase = std::fmod(4 * std::numbers::pi - 2 * std::numbers::pi * f * seconds, 2 * std::numbers::pi);
    parameters.insert(QStringLiteral("phi3"), phase);
    cpg.insert(QStringLiteral("parameters"), parameters);
    gait.insert(QStringLiteral("cpg"), cpg);
    const QString path = dir.filePath(QStringLiteral("leaving-zero.json"));
    QFile out(path);
    EXPECT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(gait).toJson());
    return path;
}

TEST(DiagnosisLink, StuckModuleDiagnosedWithinASecondOfOnset)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"),
                              QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--fail-at"),
                              QStringLiteral("2:3:stuck=0")}));
    const QString gait = gaitLeavingZeroAt(dir, 2.0);
    QProcess push;
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), gait, kTo, robotd.url(), QStringLiteral("--start"),
                                          QStringLiteral("--seconds"), QStringLiteral("5")});
    ASSERT_TRUE(push.waitForStarted(10000));
    const LocoRun r = runLoco({QStringLiteral("telemetry"), kTo, robotd.url(), QStringLiteral("--seconds"),
                               QStringLiteral("4.5"), QStringLiteral("--rate"), QStringLiteral("20")});
    ASSERT_TRUE(push.waitForFinished(20000));
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(push.exitCode(), 0) << push.readAllStandardError().toStdString();

    // When it struck, in robot time, as the robot's log says.
    const auto struck = QRegularExpression(QStringLiteral("fail-at 2 s struck at robot time ([0-9.]+) s: '3:stuck=0'"))
                            .match(robotd.log());
    ASSERT_TRUE(struck.hasMatch()) << robotd.log().toStdString();
    const double onset = struck.captured(1).toDouble();

    const auto line = QRegularExpression(QStringLiteral("diagnosis: module (\\d+) stuck at ([-0-9.]+) rad since ([0-9.]+) s "
                                                        "\\(onset ([0-9.]+) s\\)"))
                          .match(r.out);
    ASSERT_TRUE(line.hasMatch()) << r.out.toStdString();
    EXPECT_EQ(line.captured(1).toInt(), 3);
    EXPECT_NEAR(line.captured(2).toDouble(), 0.0, 0.05);
    const double since = line.captured(3).toDouble();
    EXPECT_GE(since, onset);
    EXPECT_LE(since - onset, 1.0);
    EXPECT_NEAR(line.captured(4).toDouble(), onset, 0.5);
    // Only module 3.
    EXPECT_FALSE(QRegularExpression(QStringLiteral("diagnosis: module [1245] ")).match(r.out).hasMatch()) << r.out.toStdString();
    // Telemetry carries it as the module's fault (code 4, "stuck").
    EXPECT_TRUE(QRegularExpression(QStringLiteral(" 3:[-+0-9.]+/[-+0-9.]+stuck")).match(r.out).hasMatch()) << r.out.toStdString();
}

TEST(DiagnosisLink, BadFailAtIsRefusedNamingTheOption)
{
    for (const char *value : {"2", "x:3:stuck", "2:9:stuck", "-1:3:limp", "2:3:wobbly"}) {
        const testsupport::ProcessRun run = testsupport::runBounded(
            QStringLiteral(LOCO_ROBOTD),
            {QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"), QStringLiteral("--listen"),
             QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--no-key"), QStringLiteral("--fail-at"),
             QString::fromLatin1(value)},
            10000, kSourceDir);
        EXPECT_TRUE(run.exitedNormally) << value;
        EXPECT_EQ(run.exitCode, 2) << value;
        EXPECT_TRUE(QString::fromUtf8(run.err).startsWith(QLatin1String("--fail-at:"))) << value << ": "
                                                                                        << run.err.constData();
    }
}

} // namespace
} // namespace loco::hwtest
