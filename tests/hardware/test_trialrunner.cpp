// SPDX-License-Identifier: GPL-3.0-or-later
// TrialRunner against the real loco-robotd with its tracker: a sequence of
// trials with reset requests, a put back by hand, and the failures a user
// must be told about.
#include "eventloop.h"
#include "robotdrunner.h"

#include "fitness/evaluation.h"
#include "gait/gait.h"
#include "hardware/linkurl.h"
#include "hardware/posesource.h"
#include "hardware/robotclient.h"
#include "hardware/trialrunner.h"
#include "organism/gridfile.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <optional>

using namespace loco;
using namespace loco::hwtest;

namespace {

void ensureApp()
{
    ensureCoreApp("test_hw_trialrunner");
}

const QString kGaitPath = kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json");

QStringList robotdArguments(QStringList extra)
{
    return QStringList{QStringLiteral("--robot"), kSourceDir + QStringLiteral("/robots/snake5.grid"), QStringLiteral("--listen"),
                       QStringLiteral("tcp://127.0.0.1:0")} +
           extra;
}

// A connected client, a pose source and a runner over them; every outcome recorded.
struct Bench
{
    explicit Bench(const QString &url, const QString &poseUrl)
    {
        ensureApp();
        const auto link = LinkUrl::parse(url);
        EXPECT_TRUE(link);
        bool connected = false;
        QObject::connect(&client, &RobotClient::connected, [&] { connected = true; });
        client.connectTo(*link);
        EXPECT_TRUE(waitFor([&] { return connected; }, 10000));
        auto made = makePoseSource(poseUrl);
        EXPECT_TRUE(made);
        poses = std::move(*made);
        runner = std::make_unique<TrialRunner>(client, *poses);
        QObject::connect(runner.get(), &TrialRunner::trialFinished, [this](const TrialRecord &r) { record = r; });
        QObject::connect(runner.get(), &TrialRunner::trialFailed, [this](const QString &m) { failure = m; });
        QObject::connect(runner.get(), &TrialRunner::putBackNeeded, [this] { ++putBacks; });
        QFile file(kGaitPath);
        EXPECT_TRUE(file.open(QIODevice::ReadOnly));
        json = file.readAll();
        auto loaded = loadGaitFile(kGaitPath.toStdString());
        EXPECT_TRUE(loaded);
        gait = *loaded;
    }
    bool run(const TrialSettings &settings)
    {
        record.reset();
        failure.reset();
        runner->run(json, gait, settings);
        return waitFor([&] { return record || failure; }, int(settings.seconds * 1000) + 20000);
    }

    RobotClient client;
    std::unique_ptr<PoseSource> poses;
    std::unique_ptr<TrialRunner> runner;
    QByteArray json;
    Gait gait;
    std::optional<TrialRecord> record;
    std::optional<QString> failure;
    int putBacks = 0;
};

// The studio's ODE simulator on the same gait, physics and seconds.
Motion predicted(const Gait &gait, double seconds)
{
    const GridParseResult grid = loadGridFile((kSourceDir + QStringLiteral("/robots/snake5.grid")).toStdString());
    const Simulator simulator(grid.organism, gait.config);
    return evaluate(simulator, gait.kind, gait.parameters, EvaluationSettings{gait.task, gait.weights, seconds}).motion;
}

} // namespace

// Two trials in a row on one runner, each put back by a reset request: the
// second finds the gait on the robot, and both walk what the simulator
// predicts (the ODE robot without a profile is the simulator, up to the real
// time stepping's start instant and tracker noise).
TEST(TrialRunner, ASequenceOfResetTrialsMatchesTheSimulator)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start(robotdArguments({QStringLiteral("--allow-reset"), QStringLiteral("--tracker")})));
    Bench bench(robotd.url(), robotd.poseUrl());
    const double seconds = 3;
    const Motion sim = predicted(bench.gait, seconds);
    ASSERT_GT(sim.dx, 0.05);
    for (int trial = 0; trial < 2; ++trial) {
        SCOPED_TRACE(trial);
        ASSERT_TRUE(bench.run(TrialSettings{seconds, true, 50}));
        ASSERT_TRUE(bench.record) << bench.failure->toStdString();
        const TrialRecord &r = *bench.record;
        EXPECT_EQ(r.uploaded, trial == 0);
        EXPECT_TRUE(r.reset);
        EXPECT_TRUE(r.firmware.contains(QLatin1String("engine ode, profile none"))) << r.firmware.toStdString();
        EXPECT_EQ(r.gaitHash, sha256File(kGaitPath));
        EXPECT_EQ(r.poseSource, robotd.poseUrl());
        EXPECT_GE(r.motion.samples, std::size_t(seconds * 50 - 2));
        EXPECT_GE(r.telemetry.size(), std::size_t(seconds * 20));
        // 10 % of the predicted distance: the tracker's 2 mm noise at each
        // end and the real-time start (the robot begins from its rest pose
        // a few ms after the ack) stay well below.
        EXPECT_NEAR(r.motion.dx, sim.dx, 0.1 * sim.dx) << "robot " << r.motion.dx << " m, simulator " << sim.dx << " m";
        EXPECT_NEAR(r.motion.dheading, sim.dheading, 0.05);
        EXPECT_NEAR(r.fitness, trialFitness(r.motion, bench.gait.task, bench.gait.weights, bench.gait.config.moduleSize), 1e-12);
    }
    EXPECT_EQ(bench.putBacks, 0);
}

TEST(TrialRunner, PutBackByHandWaitsForTheUser)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start(robotdArguments({QStringLiteral("--tracker")})));
    Bench bench(robotd.url(), robotd.poseUrl());
    QObject::connect(bench.runner.get(), &TrialRunner::putBackNeeded, bench.runner.get(), &TrialRunner::confirmPutBack,
                     Qt::QueuedConnection);
    ASSERT_TRUE(bench.run(TrialSettings{1.0, false, 20}));
    ASSERT_TRUE(bench.record) << bench.failure->toStdString();
    EXPECT_EQ(bench.putBacks, 1);
    EXPECT_FALSE(bench.record->reset);
    EXPECT_GT(bench.record->motion.dx, 0.0);
}

TEST(TrialRunner, ResetOnARobotThatTakesNoneFailsNamingWhy)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start(robotdArguments({QStringLiteral("--tracker")})));
    Bench bench(robotd.url(), robotd.poseUrl());
    ASSERT_TRUE(bench.run(TrialSettings{1.0, true, 20}));
    ASSERT_TRUE(bench.failure);
    EXPECT_TRUE(bench.failure->contains(robotd.url())) << bench.failure->toStdString();
    EXPECT_TRUE(bench.failure->contains(QLatin1String("--allow-reset"))) << bench.failure->toStdString();
    EXPECT_FALSE(bench.runner->isRunning());
}

TEST(TrialRunner, NoPoseWithinOneSecondFails)
{
    Robotd robotd;
    // A UDP source nobody sends to: open, silent.
    ASSERT_TRUE(robotd.start(robotdArguments({QStringLiteral("--allow-reset")})));
    Bench bench(robotd.url(), QStringLiteral("udp://127.0.0.1:0"));
    ASSERT_TRUE(bench.run(TrialSettings{2.0, true, 20}));
    ASSERT_TRUE(bench.failure);
    EXPECT_TRUE(bench.failure->contains(QLatin1String("no pose from udp://127.0.0.1:"))) << bench.failure->toStdString();
    EXPECT_TRUE(bench.failure->contains(QLatin1String("within 1 s"))) << bench.failure->toStdString();
}

TEST(TrialRunner, CancelStopsTheRobot)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start(robotdArguments({QStringLiteral("--allow-reset"), QStringLiteral("--tracker")})));
    Bench bench(robotd.url(), robotd.poseUrl());
    QObject::connect(bench.runner.get(), &TrialRunner::phaseChanged, [&](const QString &phase) {
        if (phase == QLatin1String("running"))
            QTimer::singleShot(500, bench.runner.get(), &TrialRunner::cancel);
    });
    ASSERT_TRUE(bench.run(TrialSettings{10.0, true, 20}));
    ASSERT_TRUE(bench.failure);
    EXPECT_TRUE(bench.failure->contains(QLatin1String("cancelled"))) << bench.failure->toStdString();
    // The stop reaches the robot: its log says why the motion ended.
    EXPECT_TRUE(waitFor([&] { return robotd.log().contains(QLatin1String("stop reason command")); }, 5000))
        << robotd.log().toStdString();
}

TEST(TrialRunner, LinkLostMidTrialFailsNamingThePeer)
{
    auto robotd = std::make_unique<Robotd>();
    ASSERT_TRUE(robotd->start(robotdArguments({QStringLiteral("--allow-reset"), QStringLiteral("--tracker")})));
    const QString url = robotd->url();
    Bench bench(url, robotd->poseUrl());
    QObject::connect(bench.runner.get(), &TrialRunner::phaseChanged, [&](const QString &phase) {
        if (phase == QLatin1String("running"))
            QTimer::singleShot(500, [&] { robotd.reset(); }); // the robot dies mid-walk
    });
    ASSERT_TRUE(bench.run(TrialSettings{10.0, true, 20}));
    ASSERT_TRUE(bench.failure);
    EXPECT_TRUE(bench.failure->contains(url)) << bench.failure->toStdString();
    // Whichever the runner hears of first: the link or the tracker going.
    EXPECT_TRUE(bench.failure->contains(QLatin1String("link lost")) || bench.failure->contains(QLatin1String("pose source")))
        << bench.failure->toStdString();
    EXPECT_FALSE(bench.runner->isRunning());
}
