// SPDX-License-Identifier: GPL-3.0-or-later
// loco against the real loco-robotd: loopback TCP, a socat pty pair, a
// lossy and a cut link, and a studio that goes silent.
#include "robotdrunner.h"

#include "cpg/cpg.h"
#include "gait/gait.h"
#include "hardware/robotclient.h"
#include "organism/gridfile.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <csignal>
#include <iostream>

using namespace loco;
using namespace loco::hwtest;

namespace {

const QString kTo = QStringLiteral("--to");

Organism robot(const QString &name)
{
    GridParseResult r = loadGridFile((kSourceDir + QStringLiteral("/robots/") + name + QStringLiteral(".grid")).toStdString());
    EXPECT_TRUE(r.ok());
    return r.organism;
}

QString robotFile(const QString &name)
{
    return kSourceDir + QStringLiteral("/robots/") + name + QStringLiteral(".grid");
}

// A sine gait for the snake, big enough to need several chunks; `phase`
// makes different files for different pushes.
QString sineGait(const QTemporaryDir &dir, const QString &name, double phase = 0.0, double amplitude = 0.6)
{
    const Organism snake = robot(QStringLiteral("snake5"));
    std::vector<double> p;
    for (int i = 0; i < snake.moduleCount(); ++i)
        p.insert(p.end(), {0.2, amplitude, phase + 1.2 * i});
    const QString path = dir.filePath(name);
    EXPECT_TRUE(saveGaitFile(gaitFor(snake, CpgKind::Sine, p), path.toStdString()));
    return path;
}

QString nonlinearGait(const QTemporaryDir &dir, const QString &name, double shift = 0.0)
{
    const Organism snake = robot(QStringLiteral("snake5"));
    std::vector<double> p;
    int k = 0;
    for (const ParameterSpec &s : cpgParameterSpecs(CpgKind::Nonlinear, snake.moduleCount()))
        p.push_back(s.lower + (s.upper - s.lower) * std::fmod(0.37 * ++k + shift, 1.0));
    const QString path = dir.filePath(name);
    EXPECT_TRUE(saveGaitFile(gaitFor(snake, CpgKind::Nonlinear, p), path.toStdString()));
    return path;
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

// The full round on one link: hello, push, start with telemetry, stop,
// emergency stop. A serial line has one peer, so there everything runs one
// command after the other; over TCP a second client records telemetry and
// emergency-stops a running gait.
void fullRound(const QString &url, const QTemporaryDir &dir, bool concurrent)
{
    const QJsonObject info = robotInfo(url);
    ASSERT_FALSE(info.isEmpty());
    EXPECT_EQ(info.value(QStringLiteral("organism_hash")).toString(),
              QString::fromStdString(robot(QStringLiteral("snake5")).contentHash()));
    EXPECT_EQ(info.value(QStringLiteral("modules")).toArray().size(), 5);
    EXPECT_EQ(info.value(QStringLiteral("state")).toString(), QStringLiteral("idle"));

    const QString gait = sineGait(dir, QStringLiteral("sine.json"));
    LocoRun r = runLoco({QStringLiteral("push"), gait, kTo, url});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(sha256File(gait))) << r.out.toStdString();
    EXPECT_EQ(robotInfo(url).value(QStringLiteral("gait_hash")).toString(), sha256File(gait));

    if (!concurrent) {
        r = runLoco({QStringLiteral("push"), gait, kTo, url, QStringLiteral("--start"), QStringLiteral("--seconds"),
                  QStringLiteral("2")});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        const QRegularExpression re(QStringLiteral("(\\d+) samples, largest \\|actual\\| ([0-9.]+) rad, largest "
                                                   "command-angle gap ([0-9.]+) rad"));
        const auto m = re.match(r.out);
        ASSERT_TRUE(m.hasMatch()) << r.out.toStdString();
        EXPECT_GE(m.captured(1).toInt(), 10);
        EXPECT_GT(m.captured(2).toDouble(), 0.2);
        EXPECT_LT(m.captured(3).toDouble(), 0.5);
        const QString csv = dir.filePath(QStringLiteral("idle.csv"));
        r = runLoco({QStringLiteral("telemetry"), kTo, url, QStringLiteral("--seconds"), QStringLiteral("0.5"),
                  QStringLiteral("--csv"), csv});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        EXPECT_GE(csvRows(csv).size(), 5 * 4);
        r = runLoco({QStringLiteral("stop"), kTo, url, QStringLiteral("--emergency")});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        EXPECT_EQ(robotInfo(url).value(QStringLiteral("state")).toString(), QStringLiteral("estopped"));
        r = runLoco({QStringLiteral("stop"), kTo, url});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        QThread::msleep(300);
        EXPECT_EQ(robotInfo(url).value(QStringLiteral("state")).toString(), QStringLiteral("idle"));
        return;
    }

    // Run it for a while and record what the robot did meanwhile.
    QProcess push;
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), gait, kTo, url, QStringLiteral("--start"),
                                          QStringLiteral("--seconds"), QStringLiteral("3")});
    ASSERT_TRUE(push.waitForStarted(10000));
    QThread::msleep(800);
    const QString csv = dir.filePath(QStringLiteral("telemetry.csv"));
    r = runLoco({QStringLiteral("telemetry"), kTo, url, QStringLiteral("--seconds"), QStringLiteral("1"),
              QStringLiteral("--csv"), csv});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList rows = csvRows(csv);
    ASSERT_GE(rows.size(), 5 * 10); // 20 Hz x 1 s x 5 modules, some slack
    int running = 0;
    double largest = 0, gap = 0;
    for (const QString &row : rows) {
        const QStringList c = row.split(QLatin1Char(','));
        ASSERT_EQ(c.size(), 9) << row.toStdString();
        if (c[1] != QLatin1String("running"))
            continue;
        ++running;
        largest = std::max(largest, std::abs(c[6].toDouble()));
        gap = std::max(gap, std::abs(c[5].toDouble() - c[6].toDouble()));
        EXPECT_LE(std::abs(c[5].toDouble()), 1.5708 + 1e-6); // clamped to the hinge range
    }
    EXPECT_GT(running, 25);
    // The simulated hinges really move, and follow their commands.
    EXPECT_GT(largest, 0.2);
    EXPECT_LT(gap, 0.5);
    ASSERT_TRUE(push.waitForFinished(20000));
    EXPECT_EQ(push.exitCode(), 0) << push.readAllStandardError().toStdString();
    EXPECT_TRUE(QString::fromUtf8(push.readAllStandardOutput()).contains(QLatin1String("stopped")));

    // Emergency stop while a gait runs: the robot freezes, the pusher gives up.
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), gait, kTo, url, QStringLiteral("--start"),
                                          QStringLiteral("--seconds"), QStringLiteral("20")});
    ASSERT_TRUE(push.waitForStarted(10000));
    bool runningNow = false;
    for (int i = 0; i < 50 && !runningNow; ++i) {
        QThread::msleep(100);
        runningNow = robotInfo(url).value(QStringLiteral("state")).toString() == QLatin1String("running");
    }
    ASSERT_TRUE(runningNow);
    r = runLoco({QStringLiteral("stop"), kTo, url, QStringLiteral("--emergency")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QLatin1String("emergency stop acknowledged")));
    EXPECT_EQ(robotInfo(url).value(QStringLiteral("state")).toString(), QStringLiteral("estopped"));
    ASSERT_TRUE(push.waitForFinished(10000));
    EXPECT_EQ(push.exitCode(), 1);
    EXPECT_TRUE(QString::fromUtf8(push.readAllStandardError()).contains(QLatin1String("emergency")));

    r = runLoco({QStringLiteral("stop"), kTo, url});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    QString state;
    for (int i = 0; i < 40 && state != QLatin1String("idle"); ++i) {
        QThread::msleep(100);
        state = robotInfo(url).value(QStringLiteral("state")).toString();
    }
    EXPECT_EQ(state, QStringLiteral("idle"));
}

} // namespace

// Disconnecting mid-upload ends the upload and the queue at once and says
// so, whatever the transport reports: nothing queued reaches a later robot.
TEST(RobotLink, DisconnectEndsQueuedWorkAndSaysSo)
{
    int argc = 1;
    char name[] = "test_hw_link";
    char *argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    const auto url = LinkUrl::parse(robotd.url());
    ASSERT_TRUE(url) << url.error().toString();
    QFile gait(sineGait(dir, QStringLiteral("g.json")));
    ASSERT_TRUE(gait.open(QIODevice::ReadOnly));

    RobotClient client;
    bool connected = false, failed = false, disconnected = false;
    QObject::connect(&client, &RobotClient::connected, [&] { connected = true; });
    QObject::connect(&client, &RobotClient::uploadFailed, [&](const QString &, bool) { failed = true; });
    QObject::connect(&client, &RobotClient::disconnected, [&] { disconnected = true; });
    client.connectTo(*url);
    QElapsedTimer clock;
    clock.start();
    while (!connected && clock.elapsed() < 10000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    ASSERT_TRUE(connected);
    client.uploadGait(gait.readAll());
    client.start(StartMode::Oscillators, 200);
    EXPECT_GT(client.pendingCommands(), 0);
    client.disconnectFromRobot();
    EXPECT_TRUE(failed);
    EXPECT_TRUE(disconnected);
    EXPECT_EQ(client.pendingCommands(), 0);
    EXPECT_FALSE(client.isConnected());
}

TEST(RobotLink, TcpHelloPushStartTelemetryStopEmergency)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    ASSERT_TRUE(robotd.url().startsWith(QLatin1String("tcp://127.0.0.1:")));
    fullRound(robotd.url(), dir, true);
}

TEST(RobotLink, SerialOverSocatPtyPair)
{
    const QString socat = QStandardPaths::findExecutable(QStringLiteral("socat"));
    if (socat.isEmpty())
        GTEST_SKIP() << "socat is not installed";
    QProcess pty;
    pty.start(socat, {QStringLiteral("-d"), QStringLiteral("-d"), QStringLiteral("pty,raw,echo=0"),
                      QStringLiteral("pty,raw,echo=0")});
    ASSERT_TRUE(pty.waitForStarted(5000));
    QStringList names;
    QByteArray err;
    for (int i = 0; i < 50 && names.size() < 2; ++i) {
        pty.waitForReadyRead(100);
        err += pty.readAllStandardError();
        names.clear();
        const QRegularExpression re(QStringLiteral("PTY is (\\S+)"));
        for (auto it = re.globalMatch(QString::fromUtf8(err)); it.hasNext();)
            names << it.next().captured(1);
    }
    ASSERT_EQ(names.size(), 2) << err.toStdString();
    {
        QTemporaryDir dir;
        Robotd robotd;
        ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                  QStringLiteral("--listen"), QStringLiteral("serial:%1?baud=115200").arg(names[0])}));
        // A serial line is a network too: the robot is paired, and every command signed.
        ASSERT_TRUE(robotd.pair(QStringLiteral("serial:%1?baud=115200").arg(names[1])));
        fullRound(QStringLiteral("serial:%1?baud=115200").arg(names[1]), dir, false);
    }
    pty.kill();
    pty.waitForFinished(5000);
}

TEST(RobotLink, CrossRefusesASnakeGait)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("cross")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    const LocoRun r = runLoco({QStringLiteral("push"), sineGait(dir, QStringLiteral("snake.json")), kTo, robotd.url()});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(robotd.url())) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QLatin1String("snake5"))) << r.err.toStdString();
    EXPECT_EQ(robotInfo(robotd.url()).value(QStringLiteral("gait_hash")).toString(), QString());
}

TEST(RobotLink, StreamsACoupledCpg)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    const LocoRun r = runLoco({QStringLiteral("push"), nonlinearGait(dir, QStringLiteral("nl.json")), kTo, robotd.url(),
                        QStringLiteral("--start"), QStringLiteral("--seconds"), QStringLiteral("1.5")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QLatin1String("streamed"))) << r.out.toStdString();
}

// Which modules a robot reports disabled in one telemetry sample.
static QStringList disabledModules(const QString &url, const QTemporaryDir &dir)
{
    const QString csv = dir.filePath(QStringLiteral("failed.csv"));
    const LocoRun r = runLoco({QStringLiteral("telemetry"), kTo, url, QStringLiteral("--seconds"), QStringLiteral("0.3"),
                               QStringLiteral("--csv"), csv});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList rows = csvRows(csv);
    EXPECT_GE(rows.size(), 5);
    QStringList disabled;
    for (const QString &row : rows.mid(0, 5)) { // the first sample's five modules
        const QStringList c = row.split(QLatin1Char(','));
        if (c.size() == 9 && c[7] == QLatin1String("disabled"))
            disabled << c[4];
    }
    return disabled;
}

TEST(RobotLink, SetFailedDisablesModulesAndNoneClearsThem)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--quiet")}));
    const QString url = robotd.url();
    LocoRun r = runLoco({QStringLiteral("set-failed"), QStringLiteral("2:stuck=0.2,4:limp"), kTo, url});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QLatin1String("failed modules 2:stuck=0.2,4:limp"))) << r.out.toStdString();
    EXPECT_EQ(disabledModules(url, dir), (QStringList{QStringLiteral("2"), QStringLiteral("4")}));

    // A module the robot does not have, or a state that does not exist: a
    // located error before anything is sent; the robot keeps its failures.
    r = runLoco({QStringLiteral("set-failed"), QStringLiteral("9:limp"), kTo, url});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QLatin1String("9:limp, column 1: module 9 does not exist"))) << r.err.toStdString();
    r = runLoco({QStringLiteral("set-failed"), QStringLiteral("3:bogus"), kTo, url});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QLatin1String("unknown state 'bogus'"))) << r.err.toStdString();
    EXPECT_EQ(disabledModules(url, dir), (QStringList{QStringLiteral("2"), QStringLiteral("4")}));

    r = runLoco({QStringLiteral("set-failed"), QStringLiteral("none"), kTo, url});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(disabledModules(url, dir).isEmpty());
}

TEST(RobotLink, UnreachableRobotIsNamed)
{
    // Port 9 on loopback: nothing listens there in a test environment.
    const LocoRun r = runLoco({QStringLiteral("robot-info"), kTo, QStringLiteral("tcp://127.0.0.1:9"), QStringLiteral("--timeout"),
                        QStringLiteral("5")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QLatin1String("tcp://127.0.0.1:9"))) << r.err.toStdString();
    EXPECT_EQ(runLoco({QStringLiteral("push"), QStringLiteral("x.json"), kTo, QStringLiteral("udp://x")}).exitCode, 2);
}

// 10 % dropped and 1 % corrupted frames each way, every command signed:
// every push completes with the hash the robot verified, or fails saying
// so; the robot's gait is always one that was pushed whole, so no damaged
// signed frame was ever acted on.
TEST(RobotLink, LossyLinkNeverCommitsAPartialGait)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.startPaired({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--drop"), QStringLiteral("0.1"),
                              QStringLiteral("--corrupt"), QStringLiteral("0.01"), QStringLiteral("--seed"),
                              QStringLiteral("7"), QStringLiteral("--quiet")}));
    int ok = 0, failed = 0;
    QString committed; // what the robot holds
    for (int i = 0; i < 12; ++i) {
        const QString gait = i % 2 ? sineGait(dir, QStringLiteral("g%1.json").arg(i), 0.1 * i)
                                   : nonlinearGait(dir, QStringLiteral("g%1.json").arg(i), 0.01 * i);
        const LocoRun r = runLoco({QStringLiteral("push"), gait, kTo, robotd.url(), QStringLiteral("--timeout"),
                            QStringLiteral("20")});
        QJsonObject info;
        for (int k = 0; k < 5 && info.isEmpty(); ++k)
            info = robotInfo(robotd.url());
        ASSERT_FALSE(info.isEmpty());
        const QString held = info.value(QStringLiteral("gait_hash")).toString();
        if (r.exitCode == 0) {
            ++ok;
            EXPECT_TRUE(r.out.contains(sha256File(gait)));
            EXPECT_EQ(held, sha256File(gait));
            committed = held;
        } else {
            ++failed;
            EXPECT_EQ(r.exitCode, 1);
            EXPECT_TRUE(r.err.contains(QLatin1String("loco push:"))) << r.err.toStdString();
            EXPECT_TRUE(held == committed || held == sha256File(gait)) << "robot holds an unknown gait";
            if (held == sha256File(gait))
                committed = held; // the commit's ack was what got lost
        }
    }
    std::cout << "lossy link: " << ok << " pushes verified, " << failed << " failed cleanly, of " << ok + failed
              << std::endl;
    RecordProperty("pushes_ok", ok);
    RecordProperty("pushes_failed", failed);
    EXPECT_GE(ok, 10);
}

// The link is cut in the middle of an upload (at several byte counts): the
// client reconnects and uploads again from the start; the robot never
// commits the piece it had.
TEST(RobotLink, DisconnectMidUploadRestartsCleanly)
{
    QTemporaryDir dir;
    const QString gait = nonlinearGait(dir, QStringLiteral("nl.json"));
    ASSERT_GT(QFile(gait).size(), 2500);
    int cases = 0;
    for (const int cut : {150, 1100, 2300, 3000}) {
        Robotd robotd;
        ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                  QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                  QStringLiteral("--disconnect-after"), QString::number(cut)}));
        const LocoRun r = runLoco({QStringLiteral("push"), gait, kTo, robotd.url()});
        ++cases;
        ASSERT_EQ(r.exitCode, 0) << "cut at " << cut << ": " << r.err.toStdString();
        EXPECT_TRUE(r.err.contains(QLatin1String("reconnecting"))) << r.err.toStdString();
        EXPECT_EQ(robotInfo(robotd.url()).value(QStringLiteral("gait_hash")).toString(), sha256File(gait));
        EXPECT_TRUE(robotd.log().contains(QLatin1String("cut after")));
    }
    std::cout << "disconnect mid-upload: " << cases << " cut points, all recovered" << std::endl;
}

// The studio process freezes (SIGSTOP) while its gait runs: the robot's
// watchdog stops the motion by itself.
TEST(RobotLink, WatchdogStopsWhenTheStudioGoesSilent)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--heartbeat-timeout"),
                              QStringLiteral("400")}));
    QProcess push;
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), sineGait(dir, QStringLiteral("s.json")), kTo,
                                          robotd.url(), QStringLiteral("--start"), QStringLiteral("--seconds"),
                                          QStringLiteral("30")});
    ASSERT_TRUE(push.waitForStarted(10000));
    bool running = false;
    for (int i = 0; i < 50 && !running; ++i) {
        QThread::msleep(100);
        running = robotInfo(robotd.url()).value(QStringLiteral("state")).toString() == QLatin1String("running");
    }
    ASSERT_TRUE(running);
    QThread::msleep(1000); // heartbeats keep it running past the timeout
    EXPECT_EQ(robotInfo(robotd.url()).value(QStringLiteral("state")).toString(), QStringLiteral("running"));
    ::kill(static_cast<pid_t>(push.processId()), SIGSTOP);
    QElapsedTimer clock;
    clock.start();
    QString state = QStringLiteral("running");
    while (state == QLatin1String("running") && clock.elapsed() < 5000) {
        QThread::msleep(50);
        state = robotInfo(robotd.url()).value(QStringLiteral("state")).toString();
    }
    const qint64 took = clock.elapsed();
    ::kill(static_cast<pid_t>(push.processId()), SIGCONT);
    push.kill();
    push.waitForFinished(5000);
    EXPECT_TRUE(state == QLatin1String("stopping") || state == QLatin1String("idle")) << state.toStdString();
    EXPECT_LT(took, 2000);
    EXPECT_TRUE(robotd.log().contains(QLatin1String("stop reason watchdog")));
    std::cout << "watchdog: motion stopped " << took << " ms after the studio froze (timeout 400 ms)" << std::endl;
}
