// SPDX-License-Identifier: GPL-3.0-or-later
// loco-robotd's engines and robot profiles through the real binary: bad
// profiles are refused with FILE:LINE:COL, hello names the engine and the
// profile, and the MuJoCo robot walks a pushed gait over loopback.
#include "robotdrunner.h"

#include "cpg/travellingwave.h"
#include "gait/gait.h"
#include "hardware/robotprofile.h"
#include "organism/gridfile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

using namespace loco;
using namespace loco::hwtest;

namespace {

QString robotFile(const QString &name)
{
    return kSourceDir + QStringLiteral("/robots/") + name + QStringLiteral(".grid");
}

QString writeText(const QTemporaryDir &dir, const QString &name, const QByteArray &text)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    return path;
}

LocoRun runRobotd(const QStringList &arguments)
{
    const testsupport::ProcessRun run =
        testsupport::runBounded(QStringLiteral(LOCO_ROBOTD), arguments, 30000, kSourceDir);
    return {run.exitedNormally ? run.exitCode : -1, QString::fromUtf8(run.out), QString::fromUtf8(run.err)};
}

// loco-robotd with the snake and `profile`: it must refuse to start.
LocoRun refusedProfile(const QString &profile)
{
    return runRobotd({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--no-key"),
                      QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--profile"),
                      profile});
}

TEST(RobotProfileCli, BadProfilesExitTwoWithTheirPlace)
{
    QTemporaryDir dir;
    struct Case
    {
        const char *file;
        QByteArray text;
        QString expected; // after "PATH:"
    };
    const Case cases[] = {
        {"unknown.json", "{\n  \"friction\": 0.5,\n  \"frictoin\": 0.4\n}\n",
         QStringLiteral("3:3: unknown key \"frictoin\"; expected one of $schema, name, description, dt,")},
        {"range.json", "{\n  \"latency_ms\": 20,\n    \"deadband_rad\": 2\n}\n",
         QStringLiteral("3:5: deadband_rad must be in [0, 0.5] rad, got 2")},
        {"simrange.json", "{ \"friction\": -1 }", QStringLiteral("1:3: friction must be in [0, 10]")},
        {"length.json", "{\n\"gain_scale\": [1, 0.8, 0.9]\n}",
         QStringLiteral("2:1: gain_scale has 3 values; the robot has 5 modules")},
        {"type.json", "{\"torque_scale\": [1, 1, \"x\", 1, 1]}",
         QStringLiteral("1:2: torque_scale of module 3 must be a number in (0, 10]")},
        {"notjson.json", "{\n  \"friction\": 0.5,\n  oops\n}\n", QStringLiteral("3:4: malformed JSON:")},
        {"twice.json", "{\"gain\": 4,\n \"gain\": 5}", QStringLiteral("2:2: \"gain\" is given twice")},
    };
    for (const Case &c : cases) {
        SCOPED_TRACE(c.file);
        const QString path = writeText(dir, QString::fromLatin1(c.file), c.text);
        const LocoRun r = refusedProfile(path);
        EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
        EXPECT_TRUE(r.err.startsWith(path + QLatin1Char(':') + c.expected)) << r.err.toStdString();
        EXPECT_FALSE(r.out.contains(QLatin1String("listening")));
    }
    const LocoRun missing = refusedProfile(dir.filePath(QStringLiteral("none.json")));
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(missing.err.contains(QLatin1String("none.json: cannot open"))) << missing.err.toStdString();
}

// The schema in docs/ lists exactly the keys loco-robotd reads.
TEST(RobotProfileFormat, SchemaListsEveryKeyTheParserKnows)
{
    QFile file(kSourceDir + QStringLiteral("/docs/robot-profile.schema.json"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject properties = QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("properties")).toObject();
    QStringList expected{QStringLiteral("$schema"), QStringLiteral("name"), QStringLiteral("description")};
    for (const SimConfigField &f : simConfigFields())
        expected << QString::fromLatin1(f.name);
    for (const char *k : profileScaleKeys())
        expected << QString::fromLatin1(k);
    for (const ProfileKey &k : profileEffectKeys())
        expected << QString::fromLatin1(k.name);
    QStringList listed = properties.keys();
    listed.sort();
    expected.sort();
    EXPECT_EQ(listed, expected);
    for (const QString &key : expected) {
        const QByteArray json = "{\"" + key.toUtf8() + "\": {}}";
        const auto parsed = parseRobotProfile(json, "p.json", 5);
        ASSERT_FALSE(parsed) << key.toStdString();
        EXPECT_EQ(parsed.error().line, 1);
        EXPECT_EQ(parsed.error().column, 2);
        EXPECT_NE(parsed.error().message.find("must be"), std::string::npos) << parsed.error().message;
    }
}

TEST(RobotProfileFormat, ReadsEveryKindOfKey)
{
    const auto parsed = parseRobotProfile(R"({"$schema": "../../docs/robot-profile.schema.json",
        "friction": 0.4, "contacts_per_pair": 2, "mass_scale": [1, 2, 1, 1, 1.5],
        "latency_ms": 30, "servo_kv": 7, "seed": 42})", "robots/profiles/x.json", 5);
    ASSERT_TRUE(parsed) << parsed.error().toString();
    EXPECT_EQ(parsed->name, "x");
    EXPECT_EQ(parsed->config.friction, 0.4);
    EXPECT_EQ(parsed->config.contactsPerPair, 2);
    EXPECT_EQ(parsed->config.gain, SimConfig{}.gain);
    EXPECT_EQ(parsed->scales.mass, (std::vector<double>{1, 2, 1, 1, 1.5}));
    EXPECT_TRUE(parsed->scales.gain.empty());
    EXPECT_EQ(parsed->effects.latencyMs, 30);
    EXPECT_EQ(parsed->effects.seed, 42u);
    EXPECT_EQ(parsed->servoKv, 7.0);
    EXPECT_EQ(parsed->simFields, (std::vector<std::string>{"friction", "contacts_per_pair"}));
    const auto empty = parseRobotProfile("{}", "none.json", 5);
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->config, SimConfig{});
    EXPECT_FALSE(empty->effects.any());
}

TEST(RobotProfileCli, EveryShippedProfileLoadsForItsRobot)
{
    // robots/profiles/NAME-ROBOT.json is for ROBOT; the others for any robot.
    // study/ holds the profiles the reality study was measured on and not
    // tuned to (docs/reality.md).
    const QDir profiles(kSourceDir + QStringLiteral("/robots/profiles"));
    QStringList files = profiles.entryList({QStringLiteral("*.json")}, QDir::Files);
    EXPECT_GE(files.size(), 4);
    const QDir study(profiles.filePath(QStringLiteral("study")));
    const QStringList studyFiles = study.entryList({QStringLiteral("*.json")}, QDir::Files);
    EXPECT_GE(studyFiles.size(), 2);
    for (const QString &file : studyFiles)
        files.append(QStringLiteral("study/") + file);
    for (const QString &file : files) {
        SCOPED_TRACE(file.toStdString());
        QString robotName = QStringLiteral("snake5");
        for (const QString &r : {QStringLiteral("snake5"), QStringLiteral("quadruped"), QStringLiteral("lizard")})
            if (file.endsWith(QLatin1Char('-') + r + QStringLiteral(".json")))
                robotName = r;
        Robotd robotd;
        ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(robotName), QStringLiteral("--listen"),
                                  QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--profile"),
                                  profiles.filePath(file)}));
        const QString firmware = robotInfo(robotd.url()).value(QStringLiteral("firmware")).toString();
        const QString name = QFileInfo(file).completeBaseName();
        EXPECT_TRUE(firmware.contains(QStringLiteral("profile ") + name)) << firmware.toStdString();
    }
}

TEST(RobotProfileCli, HelpAndHelloNameTheEngineAndTheProfile)
{
    const LocoRun help = runRobotd({QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QLatin1String("--engine <ENGINE>"))) << help.out.toStdString();
    EXPECT_TRUE(help.out.contains(QLatin1String("--profile <FILE>")));
    EXPECT_TRUE(help.out.contains(QLatin1String("mujoco")));

    const LocoRun bad = runRobotd({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                   QStringLiteral("--engine"), QStringLiteral("bullet")});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.contains(QLatin1String("--engine expects ode or mujoco, got 'bullet'")));

    Robotd plain;
    ASSERT_TRUE(plain.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                             QStringLiteral("tcp://127.0.0.1:0")}));
    EXPECT_TRUE(robotInfo(plain.url()).value(QStringLiteral("firmware")).toString().endsWith(
        QLatin1String("(engine ode, profile none)")));

    QTemporaryDir dir;
    const QString profile = writeText(dir, QStringLiteral("mine.json"), "{\"name\": \"bench unit 3\", \"friction\": 0.6}");
    Robotd profiled;
    ASSERT_TRUE(profiled.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                QStringLiteral("--engine"), QStringLiteral("mujoco"), QStringLiteral("--profile"),
                                profile}));
    EXPECT_TRUE(robotInfo(profiled.url()).value(QStringLiteral("firmware")).toString().endsWith(
        QLatin1String("(engine mujoco, profile bench unit 3)")));
}

// The x of the robot's centre on the emulator's log line for `state`.
std::optional<double> loggedCentre(const QString &log, const QString &state)
{
    const QRegularExpression re(QStringLiteral("state (?:%1) \\(stop reason [a-z_-]+\\), centre (-?[0-9.]+) (-?[0-9.]+) m")
                                    .arg(state));
    std::optional<double> x;
    auto it = re.globalMatch(log);
    while (it.hasNext())
        x = it.next().captured(1).toDouble(); // the last one
    return x;
}

QStringList csvRows(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QStringList rows = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    if (!rows.isEmpty())
        rows.removeFirst();
    return rows;
}

TEST(RobotProfileCli, MujocoRobotFollowsAPushedWaveAndCrawlsForward)
{
    QTemporaryDir dir;
    GridParseResult snake = loadGridFile(robotFile(QStringLiteral("snake5")).toStdString());
    ASSERT_TRUE(snake.ok());
    const QString gait = dir.filePath(QStringLiteral("wave.json"));
    ASSERT_TRUE(saveGaitFile(gaitFor(snake.organism, CpgKind::Sine, forwardWave(5)), gait.toStdString()));

    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--engine"),
                              QStringLiteral("mujoco")}));
    QProcess push;
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), gait, QStringLiteral("--to"), robotd.url(),
                                          QStringLiteral("--start"), QStringLiteral("--seconds"), QStringLiteral("8")});
    ASSERT_TRUE(push.waitForStarted(10000));
    QThread::msleep(1500);
    const QString csv = dir.filePath(QStringLiteral("telemetry.csv"));
    const LocoRun r = runLoco({QStringLiteral("telemetry"), QStringLiteral("--to"), robotd.url(),
                               QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--csv"), csv});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    double largest = 0, gap = 0;
    int running = 0;
    for (const QString &row : csvRows(csv)) {
        const QStringList c = row.split(QLatin1Char(','));
        ASSERT_EQ(c.size(), 9) << row.toStdString();
        if (c[1] != QLatin1String("running"))
            continue;
        ++running;
        largest = std::max(largest, std::abs(c[6].toDouble()));
        gap = std::max(gap, std::abs(c[5].toDouble() - c[6].toDouble()));
    }
    EXPECT_GT(running, 50);
    EXPECT_GT(largest, 0.3) << "MuJoCo's hinges follow the wave (amplitude 0.63 rad)";
    EXPECT_LT(gap, 0.5);
    ASSERT_TRUE(push.waitForFinished(30000));
    EXPECT_EQ(push.exitCode(), 0) << push.readAllStandardError().toStdString();
    QThread::msleep(300);
    const QString log = robotd.log();
    const auto started = loggedCentre(log, QStringLiteral("running"));
    const auto stopped = loggedCentre(log, QStringLiteral("idle|stopping"));
    ASSERT_TRUE(started && stopped) << log.toStdString();
    EXPECT_GT(*stopped - *started, 0.05) << "8 s of the wave moves the snake forward in MuJoCo\n" << log.toStdString();
}

} // namespace
