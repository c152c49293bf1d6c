// SPDX-License-Identifier: GPL-3.0-or-later
// loco-robotd's clock through a stall of its process, as a busy machine
// makes one: telemetry is sampled on the robot's clock, every period, and a
// stall shorter than half a second costs no robot time. A calibration
// replays exactly these samples; a gap in them is a gap in its fit.
#include "eventloop.h"
#include "robotdrunner.h"

#include "hardware/linkurl.h"
#include "hardware/robotclient.h"

#include <QThread>

#include <csignal>
#include <cstdint>
#include <vector>

using namespace loco;
using namespace loco::hwtest;

TEST(RobotClock, AStalledRobotStillSendsEveryTelemetrySampleOfItsClock)
{
    ensureCoreApp("test_hw_robotclock");
    constexpr int kHz = 100;              // the most a robot session sends
    constexpr std::uint64_t kStallMs = 250; // longer than the old catch-up's fifth of a second
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0")}));
    RobotClient client;
    bool connected = false;
    std::vector<std::uint64_t> times;
    QObject::connect(&client, &RobotClient::connected, [&] { connected = true; });
    QObject::connect(&client, &RobotClient::telemetryReceived,
                     [&](const Telemetry &t) { times.push_back(t.robotTimeUs); });
    client.connectTo(*LinkUrl::parse(robotd.url()));
    ASSERT_TRUE(waitFor([&] { return connected; }, 10000));
    client.requestTelemetry(kHz);
    ASSERT_TRUE(waitFor([&] { return times.size() >= 50; }, 10000));

    const std::size_t before = times.size();
    ::kill(static_cast<pid_t>(robotd.pid()), SIGSTOP);
    QThread::msleep(kStallMs);
    ::kill(static_cast<pid_t>(robotd.pid()), SIGCONT);
    ASSERT_TRUE(waitFor([&] { return times.size() >= before + 100; }, 10000));

    // One sample every period of robot time, through the stall too.
    std::uint64_t longest = 0;
    for (std::size_t i = 1; i < times.size(); ++i) {
        ASSERT_GT(times[i], times[i - 1]);
        longest = std::max(longest, times[i] - times[i - 1]);
    }
    EXPECT_LE(longest, std::uint64_t(1500000 / kHz)) << "a " << longest << " us gap in the robot's telemetry";
    // The body caught up: the samples span the wall time that passed.
    EXPECT_GE(times.back() - times[before - 1], kStallMs * 1000);
    EXPECT_FALSE(robotd.log().contains(QLatin1String("dropped"))) << robotd.log().toStdString();
}
