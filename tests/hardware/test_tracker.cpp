// SPDX-License-Identifier: GPL-3.0-or-later
// loco-robotd's tracker (docs/pose-source.md) and reset request
// (docs/protocol.md) against the real binary over loopback sockets.
#include "eventloop.h"
#include "robotdrunner.h"

#include "hardware/linkurl.h"
#include "hardware/posesource.h"
#include "hardware/robotclient.h"
#include "hardware/udpposesource.h"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <cmath>
#include <numbers>
#include <vector>

using namespace loco;
using namespace loco::hwtest;

namespace {

void ensureApp()
{
    ensureCoreApp("test_hw_tracker");
}

QString robotFile(const QString &name)
{
    return kSourceDir + QStringLiteral("/robots/") + name + QStringLiteral(".grid");
}

QString walkingGait()
{
    return kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json");
}

// Collects what a pose source reports.
struct Collector
{
    std::vector<PoseSample> poses;
    QStringList errors;
    bool opened = false;
    void attach(PoseSource *source)
    {
        QObject::connect(source, &PoseSource::opened, [this] { opened = true; });
        QObject::connect(source, &PoseSource::poseReceived, [this](const PoseSample &s) { poses.push_back(s); });
        QObject::connect(source, &PoseSource::errorOccurred, [this](const QString &e) { errors << e; });
    }
};

double sd(const std::vector<double> &v)
{
    double mean = 0;
    for (double x : v)
        mean += x;
    mean /= double(v.size());
    double ss = 0;
    for (double x : v)
        ss += (x - mean) * (x - mean);
    return std::sqrt(ss / double(v.size() - 1));
}

// Rate from the robot time stamps, and the noise of a body at rest.
struct TraceFigures
{
    double rateHz = 0;
    double xSd = 0, ySd = 0, headingSd = 0;
};

TraceFigures figures(const std::vector<PoseSample> &poses)
{
    TraceFigures f;
    f.rateHz = double(poses.size() - 1) / (poses.back().t - poses.front().t);
    std::vector<double> x, y, h;
    for (const PoseSample &s : poses) {
        x.push_back(s.x);
        y.push_back(s.y);
        h.push_back(s.heading);
    }
    f.xSd = sd(x);
    f.ySd = sd(y);
    f.headingSd = sd(h);
    return f;
}

// Poses of a robot at rest over TCP: `count` samples, after it has settled.
std::vector<PoseSample> restingTrace(const QString &poseUrl, std::size_t count)
{
    auto source = makePoseSource(poseUrl);
    EXPECT_TRUE(source);
    if (!source)
        return {};
    Collector c;
    c.attach(source->get());
    (*source)->open();
    EXPECT_TRUE(waitFor([&] { return c.poses.size() >= count + 10; }, 20000)) << c.errors.join(QLatin1Char(' ')).toStdString();
    EXPECT_TRUE(c.errors.isEmpty()) << c.errors.join(QLatin1Char(' ')).toStdString();
    if (c.poses.size() < count + 10)
        return {};
    return std::vector<PoseSample>(c.poses.begin() + 10, c.poses.begin() + 10 + std::ptrdiff_t(count));
}

} // namespace

TEST(Tracker, RateAndNoiseAsDocumented)
{
    ensureApp();
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--pose-listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    ASSERT_TRUE(robotd.poseUrl().startsWith(QLatin1String("tcp://127.0.0.1:"))) << robotd.poseUrl().toStdString();
    const auto trace = restingTrace(robotd.poseUrl(), 200); // 4 s at 50 Hz
    ASSERT_EQ(trace.size(), 200u);
    const TraceFigures f = figures(trace);
    EXPECT_GE(f.rateHz, 20);
    EXPECT_NEAR(f.rateHz, 50, 1); // stamps in robot time: exact whatever the wall clock does
    // Documented: 2 mm on x and y, 0.3° on the heading. An estimate from
    // 200 samples is within ±20 % at far beyond 3 sigma (sd of sd ≈ 5 %).
    EXPECT_NEAR(f.xSd, 0.002, 0.0004);
    EXPECT_NEAR(f.ySd, 0.002, 0.0004);
    EXPECT_NEAR(f.headingSd, 0.3 * std::numbers::pi / 180, 0.06 * std::numbers::pi / 180);
    // The resting snake's centre: the middle module, 0.2 m along x.
    EXPECT_NEAR(trace.back().x, 0.2, 0.01);
}

TEST(Tracker, ZeroNoiseIsExactAndRateIsTheOneAsked)
{
    ensureApp();
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--tracker"), QStringLiteral("--pose-noise"),
                              QStringLiteral("0"), QStringLiteral("--pose-rate"), QStringLiteral("25")}));
    // --tracker beside a link on port 0: any free port.
    ASSERT_FALSE(robotd.poseUrl().isEmpty());
    const auto trace = restingTrace(robotd.poseUrl(), 50);
    ASSERT_EQ(trace.size(), 50u);
    const TraceFigures f = figures(trace);
    EXPECT_NEAR(f.rateHz, 25, 0.5);
    EXPECT_LT(f.xSd, 1e-5);
    EXPECT_LT(f.headingSd, 1e-5);
}

TEST(Tracker, UdpDatagramsToAStudio)
{
    ensureApp();
    UdpPoseSource studio(QStringLiteral("127.0.0.1"), 0);
    Collector c;
    c.attach(&studio);
    studio.open();
    ASSERT_TRUE(waitFor([&] { return c.opened; }));
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--pose-to"),
                              QStringLiteral("udp://127.0.0.1:%1").arg(studio.boundPort())}));
    ASSERT_TRUE(waitFor([&] { return c.poses.size() >= 60; }));
    EXPECT_TRUE(c.errors.isEmpty()) << c.errors.join(QLatin1Char(' ')).toStdString();
    const TraceFigures f = figures(std::vector<PoseSample>(c.poses.begin() + 5, c.poses.begin() + 60));
    EXPECT_NEAR(f.rateHz, 50, 1);
}

TEST(Tracker, RefusesTooLowARateAndStrayOptions)
{
    const testsupport::ProcessRun low = testsupport::runBounded(
        QStringLiteral(LOCO_ROBOTD),
        {QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--no-key"), QStringLiteral("--listen"),
         QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--tracker"), QStringLiteral("--pose-rate"), QStringLiteral("10")},
        10000, kSourceDir);
    EXPECT_EQ(low.exitCode, 2);
    EXPECT_TRUE(QString::fromUtf8(low.err).contains(QLatin1String("--pose-rate expects 20..500"))) << low.err.toStdString();
    const testsupport::ProcessRun stray = testsupport::runBounded(
        QStringLiteral(LOCO_ROBOTD),
        {QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--no-key"), QStringLiteral("--listen"),
         QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--pose-noise"), QStringLiteral("1")},
        10000, kSourceDir);
    EXPECT_EQ(stray.exitCode, 2);
    EXPECT_TRUE(QString::fromUtf8(stray.err).contains(QLatin1String("without a tracker"))) << stray.err.toStdString();
}

namespace {

// A connected client of `url`, or nullptr.
std::unique_ptr<RobotClient> connectedClient(const QString &url)
{
    auto link = LinkUrl::parse(url);
    EXPECT_TRUE(link);
    if (!link)
        return nullptr;
    auto client = std::make_unique<RobotClient>();
    bool connected = false;
    QObject::connect(client.get(), &RobotClient::connected, [&] { connected = true; });
    client->connectTo(*link);
    if (!waitFor([&] { return connected; }))
        return nullptr;
    client->disconnect();
    return client;
}

struct Answer
{
    bool acked = false;
    bool nacked = false;
    NackReason reason = NackReason::Malformed;
    QString message;
};

Answer resetAnswer(RobotClient &client)
{
    Answer a;
    QObject::connect(&client, &RobotClient::commandAcked, [&](MessageType t) { a.acked |= t == MessageType::ResetRequest; });
    QObject::connect(&client, &RobotClient::commandNacked, [&](MessageType t, NackReason r, const QString &m) {
        if (t != MessageType::ResetRequest)
            return;
        a.nacked = true;
        a.reason = r;
        a.message = m;
    });
    client.requestReset();
    waitFor([&] { return a.acked || a.nacked; });
    client.disconnect();
    return a;
}

} // namespace

TEST(Reset, RefusedWithoutAllowReset)
{
    ensureApp();
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    auto client = connectedClient(robotd.url());
    ASSERT_TRUE(client);
    const Answer a = resetAnswer(*client);
    ASSERT_TRUE(a.nacked);
    EXPECT_EQ(a.reason, NackReason::ResetRefused);
    EXPECT_TRUE(a.message.contains(QLatin1String("started without --allow-reset"))) << a.message.toStdString();
}

TEST(Reset, AcceptedWhenIdleBringsThePoseBackAfterAWalk)
{
    ensureApp();
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--tracker"), QStringLiteral("--pose-noise"),
                              QStringLiteral("0"), QStringLiteral("--allow-reset")}));
    const auto before = restingTrace(robotd.poseUrl(), 5);
    ASSERT_FALSE(before.empty());
    const PoseSample rest = before.back();

    // Walk for 3 s (0.12 m in the simulator) with the real loco, which stops it at the end.
    QProcess push;
    push.start(QStringLiteral(LOCO_BIN), {QStringLiteral("push"), walkingGait(), QStringLiteral("--to"), robotd.url(),
                                          QStringLiteral("--start"), QStringLiteral("--seconds"), QStringLiteral("3")});
    ASSERT_TRUE(push.waitForStarted(10000));
    // While it walks a reset is refused: another client controls the moving
    // body (the controller itself gets InMotion; test_session covers it).
    QThread::msleep(1500);
    {
        auto client = connectedClient(robotd.url());
        ASSERT_TRUE(client);
        const Answer moving = resetAnswer(*client);
        ASSERT_TRUE(moving.nacked) << "a reset was accepted while walking";
        EXPECT_EQ(moving.reason, NackReason::Controlled) << moving.message.toStdString();
    }
    ASSERT_TRUE(push.waitForFinished(30000));
    ASSERT_EQ(push.exitCode(), 0) << push.readAllStandardError().toStdString();
    QThread::msleep(500); // stopping: the hinges back to zero
    const auto walked = restingTrace(robotd.poseUrl(), 5);
    ASSERT_FALSE(walked.empty());
    const double away = std::hypot(walked.back().x - rest.x, walked.back().y - rest.y);
    ASSERT_GT(away, 0.05) << "the gait did not move the robot; nothing to reset";

    auto client = connectedClient(robotd.url());
    ASSERT_TRUE(client);
    const Answer a = resetAnswer(*client);
    ASSERT_TRUE(a.acked) << a.message.toStdString();
    const auto after = restingTrace(robotd.poseUrl(), 5);
    ASSERT_FALSE(after.empty());
    EXPECT_LT(std::hypot(after.back().x - rest.x, after.back().y - rest.y), 0.005);
    EXPECT_NEAR(after.back().heading, 0, 0.01);
    EXPECT_TRUE(robotd.log().contains(QLatin1String("reset by peer"))) << robotd.log().toStdString();
}
