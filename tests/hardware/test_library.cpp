// SPDX-License-Identifier: GPL-3.0-or-later
// Gait libraries through the real loco and loco-robotd over loopback TCP:
// the bundle signed for a paired robot, refused for another organism, and a
// detached library run that goes on when the studio has gone.
#include "eventloop.h"
#include "robotdrunner.h"
#include "librarytestsupport.h"

#include "gait/gaitlibrary.h"
#include "hardware/librarybundle.h"
#include "hardware/robotclient.h"
#include "hardware/uploadassembler.h"
#include "organism/gridfile.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cmath>

using namespace loco;
using namespace loco::librarytest;
using namespace loco::hwtest;

namespace {

GaitLibrary library(const Organism &o)
{
    GaitLibrary lib;
    lib.organismName = o.name();
    lib.organismHash = o.contentHash();
    lib.moduleCount = o.moduleCount();
    lib.entries.push_back({FailureScenario{}, sine(o, 0.4, 0.5, 0.7), {}, {}});
    FailureScenario stuck;
    stuck.set(2, ModuleFailure{ModuleHealth::Stuck, 0});
    lib.entries.push_back({stuck, sine(o, 0.3, 0.4, 2.0), {}, {}});
    lib.robust = sine(o, 0.35, 0.45, 1.5);
    return lib;
}

QString saved(const GaitLibrary &lib, const QTemporaryDir &dir, const char *name)
{
    const QString path = dir.filePath(QLatin1String(name));
    EXPECT_TRUE(saveGaitLibraryFile(lib, path.toStdString()));
    return path;
}

// "gait        <hex>" of loco robot-info.
QString committedHash(const QString &url)
{
    const LocoRun info = runLoco({QStringLiteral("robot-info"), QStringLiteral("--to"), url});
    const auto m = QRegularExpression(QStringLiteral("\\ngait\\s+([0-9a-f]{64})")).match(info.out);
    return m.hasMatch() ? m.captured(1) : QString();
}

void ensureApp()
{
    ensureCoreApp("test_hw_library");
}

} // namespace

TEST(GaitLibraryLink, APairedRobotCommitsTheBundleSignedUnderItsKey)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.startPaired({QStringLiteral("--robot"), QStringLiteral("robots/snake3.grid"),
                                    QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0")}));
    const Organism o = robot("snake3");
    const GaitLibrary lib = library(o);
    QTemporaryDir dir;
    const QString path = saved(lib, dir, "lib.json");
    const LocoRun push = runLoco({QStringLiteral("push"), path, QStringLiteral("--to"), robotd.url()});
    ASSERT_EQ(push.exitCode, 0) << push.err.toStdString();
    EXPECT_TRUE(push.out.contains(QLatin1String("2 entries and a robust gait"))) << push.out.toStdString();
    EXPECT_TRUE(push.out.contains(QLatin1String(", signed)"))) << push.out.toStdString();
    // What the robot holds is the bundle signed under its own key, byte for byte.
    const auto key = LinkKey::load(robotd.keyFile());
    ASSERT_TRUE(key);
    const auto bundle = encodeLibraryBundle(lib, *key);
    EXPECT_EQ(committedHash(robotd.url()), QString::fromStdString(toHex(sha256Of(bundle))));
}

TEST(GaitLibraryLink, ALibraryForAnotherOrganismIsRefusedNamingBoth)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    QTemporaryDir dir;
    const QString path = saved(library(robot("snake5")), dir, "snake5.json");
    const LocoRun push = runLoco({QStringLiteral("push"), path, QStringLiteral("--to"), robotd.url()});
    EXPECT_EQ(push.exitCode, 2) << push.err.toStdString();
    EXPECT_TRUE(push.err.contains(QLatin1String("snake5")) && push.err.contains(QLatin1String("snake3")))
        << push.err.toStdString();
    EXPECT_TRUE(committedHash(robotd.url()).isEmpty());
}

TEST(GaitLibraryLink, ADetachedLibraryRunGoesOnWhenTheStudioHasGone)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--heartbeat-timeout"),
                              QStringLiteral("300")}));
    QTemporaryDir dir;
    const QString path = saved(library(robot("snake3")), dir, "lib.json");
    const LocoRun push = runLoco({QStringLiteral("push"), path, QStringLiteral("--to"), robotd.url(),
                                  QStringLiteral("--start"), QStringLiteral("--detach")});
    ASSERT_EQ(push.exitCode, 0) << push.err.toStdString();
    EXPECT_TRUE(push.out.contains(QLatin1String("detached"))) << push.out.toStdString();
    QThread::msleep(1000); // beyond the watchdog's 300 ms, with the studio gone
    const LocoRun info = runLoco({QStringLiteral("robot-info"), QStringLiteral("--to"), robotd.url()});
    EXPECT_TRUE(QRegularExpression(QStringLiteral("\\nstate\\s+running")).match(info.out).hasMatch()) << info.out.toStdString();
    // Nobody controls it now: another studio stops it.
    const LocoRun stop = runLoco({QStringLiteral("stop"), QStringLiteral("--to"), robotd.url()});
    EXPECT_EQ(stop.exitCode, 0) << stop.err.toStdString();

    // Without --detach the same run ends with its studio (link lost or watchdog).
    const LocoRun attached = runLoco({QStringLiteral("push"), path, QStringLiteral("--to"), robotd.url(),
                                      QStringLiteral("--start"), QStringLiteral("--seconds"), QStringLiteral("0.5")});
    ASSERT_EQ(attached.exitCode, 0) << attached.err.toStdString();
    QThread::msleep(1500); // its stop, then back to the zero pose at the slew limit
    const LocoRun after = runLoco({QStringLiteral("robot-info"), QStringLiteral("--to"), robotd.url()});
    EXPECT_TRUE(QRegularExpression(QStringLiteral("\\nstate\\s+idle")).match(after.out).hasMatch()) << after.out.toStdString();
}

TEST(GaitLibraryLink, ATrialOfALibraryRunsItAndListsTheSwitches)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--allow-reset"),
                              QStringLiteral("--tracker")}));
    QTemporaryDir dir;
    // The healthy entry a gait that walks well (the reference), so the ratio stands clear of tracker noise.
    GaitLibrary lib = library(robot("snake3"));
    auto reference = loadGaitFile((kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake3.json")).toStdString());
    ASSERT_TRUE(reference);
    ASSERT_EQ(reference->kind, CpgKind::Sine);
    lib.entries[0].gait = *reference;
    const QString path = saved(lib, dir, "lib.json");
    const LocoRun trial = runLoco({QStringLiteral("trial"), path, QStringLiteral("--to"), robotd.url(),
                                   QStringLiteral("--pose-from"), robotd.poseUrl(), QStringLiteral("--reset"),
                                   QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--json")});
    ASSERT_EQ(trial.exitCode, 0) << trial.err.toStdString();
    const QJsonObject out = QJsonDocument::fromJson(trial.out.toUtf8()).object();
    EXPECT_EQ(out.value(QStringLiteral("library")).toObject().value(QStringLiteral("entries")).toInt(), 2);
    EXPECT_TRUE(out.value(QStringLiteral("switches")).isArray());
    EXPECT_TRUE(out.value(QStringLiteral("uploaded")).toBool());
    // The unpaired robot holds the unsigned bundle; it played the healthy entry, as predicted (same engine).
    EXPECT_EQ(out.value(QStringLiteral("gait_hash")).toString(),
              QString::fromStdString(toHex(sha256Of(encodeLibraryBundle(lib, std::nullopt)))));
    EXPECT_GT(out.value(QStringLiteral("robot")).toObject().value(QStringLiteral("dx")).toDouble(), 0.02);
    EXPECT_GT(out.value(QStringLiteral("ratio")).toDouble(), 0.7) << trial.out.toStdString();
}

// The whole point: module 2 sticks two seconds into a detached run whose
// studio has gone; the robot diagnoses it and switches to the library's gait
// for it within a second of the onset (robot time), telling a watcher.
TEST(GaitLibraryLink, TheRobotSwitchesByItselfWithinASecondWithTheStudioGone)
{
    ensureApp();
    constexpr double kOnset = 2.0; // s into the motion
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--heartbeat-timeout"),
                              QStringLiteral("300"), QStringLiteral("--fail-at"), QStringLiteral("2:2:stuck=0")}));
    QTemporaryDir dir;
    const QString path = saved(library(robot("snake3")), dir, "lib.json");

    // A watcher: telemetry only, it controls nothing.
    RobotClient watcher;
    std::vector<GaitSwitched> switches;
    std::optional<double> startRobotTime;
    bool connected = false;
    RobotState lastState = RobotState::Idle;
    QObject::connect(&watcher, &RobotClient::connected, [&] { connected = true; });
    QObject::connect(&watcher, &RobotClient::gaitSwitched, [&](const GaitSwitched &g) { switches.push_back(g); });
    QObject::connect(&watcher, &RobotClient::telemetryReceived, [&](const Telemetry &t) {
        lastState = RobotState(t.state);
        if (!startRobotTime && lastState == RobotState::Running)
            startRobotTime = double(t.robotTimeUs) * 1e-6 - double(t.gaitTime);
    });
    watcher.connectTo(*LinkUrl::parse(robotd.url()));
    ASSERT_TRUE(waitFor([&] { return connected; }, 10000));
    watcher.requestTelemetry(20);

    const LocoRun push = runLoco({QStringLiteral("push"), path, QStringLiteral("--to"), robotd.url(),
                                  QStringLiteral("--start"), QStringLiteral("--detach")});
    ASSERT_EQ(push.exitCode, 0) << push.err.toStdString();
    ASSERT_TRUE(waitFor([&] { return !switches.empty(); }, 15000)) << robotd.log().toStdString();
    ASSERT_TRUE(startRobotTime);
    const GaitSwitched &g = switches.front();
    EXPECT_EQ(g.choice, SwitchChoice::Entry) << g.note;
    EXPECT_EQ(g.entryIndex, 1) << g.note;
    const auto diagnosed = FailureScenario::parse(g.scenario, 3);
    ASSERT_TRUE(diagnosed) << g.scenario;
    ASSERT_EQ(diagnosed->failures().size(), 1u) << g.scenario;
    EXPECT_EQ(diagnosed->failure(2).health, ModuleHealth::Stuck) << g.scenario;
    const double latency = double(g.robotTimeUs) * 1e-6 - (*startRobotTime + kOnset);
    EXPECT_GT(latency, 0.0);
    EXPECT_LE(latency, 1.0) << "switched " << latency << " s after the onset";
    std::printf("onset to switch: %.3f s (robot time)\n", latency);
    // It walks on, and its own log says so.
    waitFor([&] { return false; }, 300);
    EXPECT_EQ(lastState, RobotState::Running);
    EXPECT_TRUE(robotd.log().contains(QLatin1String("gait switch at robot time"))) << robotd.log().toStdString();
    EXPECT_EQ(switches.size(), 1u); // one failure, one switch
    const LocoRun stop = runLoco({QStringLiteral("stop"), QStringLiteral("--to"), robotd.url()});
    EXPECT_EQ(stop.exitCode, 0) << stop.err.toStdString();
}
