// SPDX-License-Identifier: GPL-3.0-or-later
// The pose line protocol (docs/pose-source.md) and its TCP and UDP sources
// against real loopback sockets feeding a known trace.
#include "hardware/poselineparser.h"
#include "hardware/posesource.h"
#include "hardware/poseurl.h"
#include "hardware/udpposesource.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QUdpSocket>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

using namespace loco;

namespace {

QCoreApplication &app()
{
    static int argc = 1;
    static char name[] = "test_hw_posesource";
    static char *argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

// Runs the event loop until `done` or 5 s.
template <typename Done>
bool waitFor(Done done)
{
    QElapsedTimer clock;
    clock.start();
    while (!done() && clock.elapsed() < 5000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    return done();
}

// A trace a bridge would send: 20 samples at 50 Hz walking along x, with a
// comment, a blank line and CRLF endings mixed in.
std::string knownTrace()
{
    std::string text = "# t x y heading from a test bridge\n\n";
    for (int i = 0; i < 20; ++i) {
        text += std::to_string(i * 0.02) + " " + std::to_string(0.01 * i) + " -0.5 " + std::to_string(0.001 * i);
        text += i % 3 == 0 ? "\r\n" : "\n";
    }
    return text;
}

} // namespace

TEST(PoseLine, ReadsFourDecimalsAndSkipsCommentsAndBlanks)
{
    std::string why;
    const auto s = PoseLineParser::parseLine("  12.5\t0.25 -1e-3  3.14159 # camera 2", why);
    ASSERT_TRUE(s) << why;
    EXPECT_DOUBLE_EQ(s->t, 12.5);
    EXPECT_DOUBLE_EQ(s->x, 0.25);
    EXPECT_DOUBLE_EQ(s->y, -0.001);
    EXPECT_DOUBLE_EQ(s->heading, 3.14159);
    EXPECT_FALSE(PoseLineParser::parseLine("# only a comment", why));
    EXPECT_TRUE(why.empty());
    EXPECT_FALSE(PoseLineParser::parseLine("   ", why));
    EXPECT_TRUE(why.empty());
}

TEST(PoseLine, MalformedLinesSayWhy)
{
    std::string why;
    EXPECT_FALSE(PoseLineParser::parseLine("1 2 3", why));
    EXPECT_NE(why.find("3 fields"), std::string::npos) << why;
    EXPECT_FALSE(PoseLineParser::parseLine("1 2 3 4 5", why));
    EXPECT_NE(why.find("more than 4"), std::string::npos) << why;
    EXPECT_FALSE(PoseLineParser::parseLine("1 0,25 3 4", why));
    EXPECT_NE(why.find("field 2 '0,25'"), std::string::npos) << why;
    EXPECT_FALSE(PoseLineParser::parseLine("1 nan 3 4", why));
    EXPECT_NE(why.find("field 2"), std::string::npos) << why;
    EXPECT_FALSE(PoseLineParser::parseLine("1 2 3 inf", why));
    EXPECT_NE(why.find("field 4"), std::string::npos) << why;
}

TEST(PoseLine, StreamKeepsPartialLinesAndNumbersProblems)
{
    PoseLineParser parser;
    auto a = parser.feed("0.0 1 2 3\n0.02 1.5");
    EXPECT_EQ(a.samples.size(), 1u);
    auto b = parser.feed(" 2 3\nbroken line\n0.04 2 2 3\n");
    ASSERT_EQ(b.samples.size(), 2u);
    EXPECT_DOUBLE_EQ(b.samples[0].x, 1.5);
    EXPECT_DOUBLE_EQ(b.samples[1].t, 0.04);
    ASSERT_EQ(b.problems.size(), 1u);
    EXPECT_EQ(b.problems[0].line, 3u);
    EXPECT_EQ(parser.lines(), 4u);
}

TEST(PoseLine, OverlongLineIsSkippedWholeAndBounded)
{
    PoseLineParser parser;
    const std::string junk(100000, '7'); // a peer that never sends a newline
    auto a = parser.feed(junk);
    EXPECT_TRUE(a.samples.empty());
    EXPECT_TRUE(a.problems.empty());
    auto b = parser.feed("\n1 2 3 4\n");
    ASSERT_EQ(b.problems.size(), 1u);
    EXPECT_EQ(b.problems[0].line, 1u);
    EXPECT_NE(b.problems[0].message.find("longer than"), std::string::npos);
    ASSERT_EQ(b.samples.size(), 1u);
    EXPECT_DOUBLE_EQ(b.samples[0].heading, 4);
}

TEST(PoseLine, DatagramsNeedNoFinalNewline)
{
    PoseLineParser parser;
    auto a = parser.feedDatagram("1 2 3 4\n5 6 7 8");
    ASSERT_EQ(a.samples.size(), 2u);
    EXPECT_DOUBLE_EQ(a.samples[1].t, 5);
    auto b = parser.feedDatagram("9 10 11 12\n");
    ASSERT_EQ(b.samples.size(), 1u);
}

TEST(PoseUrl, ParsesAndRefuses)
{
    const auto tcp = PoseUrl::parse(QStringLiteral("tcp://127.0.0.1:7701"));
    ASSERT_TRUE(tcp);
    EXPECT_EQ(tcp->kind, PoseUrl::Kind::Tcp);
    EXPECT_EQ(tcp->port, 7701);
    const auto udp = PoseUrl::parse(QStringLiteral("udp://0.0.0.0:9000"));
    ASSERT_TRUE(udp);
    EXPECT_EQ(udp->kind, PoseUrl::Kind::Udp);
    EXPECT_FALSE(PoseUrl::parse(QStringLiteral("serial:/dev/ttyUSB0")));
    EXPECT_FALSE(PoseUrl::parse(QStringLiteral("tcp://host:70000")));
    EXPECT_EQ(PoseUrl::besideLink(QStringLiteral("127.0.0.1"), 7700).toString(), QStringLiteral("tcp://127.0.0.1:7701"));
    EXPECT_FALSE(makePoseSource(QStringLiteral("http://x:1")));
}

TEST(PoseSource, TcpReadsAKnownTraceAndReportsTheBadLineOnce)
{
    app();
    QTcpServer server;
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0));
    auto source = makePoseSource(QStringLiteral("tcp://127.0.0.1:%1").arg(server.serverPort()));
    ASSERT_TRUE(source) << source.error().toString();
    std::vector<PoseSample> got;
    QStringList errors;
    QObject::connect(source->get(), &PoseSource::poseReceived, [&](const PoseSample &s) { got.push_back(s); });
    QObject::connect(source->get(), &PoseSource::errorOccurred, [&](const QString &e) { errors << e; });
    (*source)->open();
    ASSERT_TRUE(waitFor([&] { return server.hasPendingConnections(); }));
    QTcpSocket *bridge = server.nextPendingConnection();
    std::string trace = knownTrace();
    // Two bad lines in the middle: the first reported, by its number, both skipped.
    const auto cut = trace.find('\n', trace.size() / 2) + 1;
    const auto firstBad = std::count(trace.begin(), trace.begin() + std::ptrdiff_t(cut), '\n') + 1;
    trace.insert(cut, "0.2 oops 1 2\n1 2\n");
    // Sent in small pieces, so lines straddle reads.
    for (std::size_t i = 0; i < trace.size(); i += 7)
        bridge->write(trace.substr(i, 7).c_str(), qint64(std::min<std::size_t>(7, trace.size() - i)));
    ASSERT_TRUE(waitFor([&] { return got.size() >= 20; }));
    ASSERT_EQ(got.size(), 20u);
    for (int i = 0; i < 20; ++i) {
        EXPECT_NEAR(got[std::size_t(i)].t, i * 0.02, 1e-9);
        EXPECT_NEAR(got[std::size_t(i)].x, 0.01 * i, 1e-9);
        EXPECT_NEAR(got[std::size_t(i)].y, -0.5, 1e-12);
    }
    ASSERT_EQ(errors.size(), 1) << errors.join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(errors[0].contains(QStringLiteral("tcp://127.0.0.1:%1").arg(server.serverPort()))) << errors[0].toStdString();
    EXPECT_TRUE(errors[0].contains(QStringLiteral("line %1:").arg(firstBad))) << errors[0].toStdString();
    EXPECT_EQ((*source)->malformedLines(), 2);
}

TEST(PoseSource, TcpRefusedConnectionIsAnError)
{
    app();
    QTcpServer server;
    ASSERT_TRUE(server.listen(QHostAddress::LocalHost, 0));
    const quint16 port = server.serverPort();
    server.close(); // nobody listens there now
    auto source = makePoseSource(QStringLiteral("tcp://127.0.0.1:%1").arg(port));
    ASSERT_TRUE(source);
    QStringList errors;
    QObject::connect(source->get(), &PoseSource::errorOccurred, [&](const QString &e) { errors << e; });
    (*source)->open();
    ASSERT_TRUE(waitFor([&] { return !errors.isEmpty(); }));
    EXPECT_TRUE(errors[0].contains(QString::number(port))) << errors[0].toStdString();
}

TEST(PoseSource, UdpReadsDatagramsOfAKnownTrace)
{
    app();
    auto source = makePoseSource(QStringLiteral("udp://127.0.0.1:0"));
    ASSERT_TRUE(source);
    auto *udp = qobject_cast<UdpPoseSource *>(source->get());
    ASSERT_NE(udp, nullptr);
    std::vector<PoseSample> got;
    QStringList errors;
    bool opened = false;
    QObject::connect(udp, &PoseSource::opened, [&] { opened = true; });
    QObject::connect(udp, &PoseSource::poseReceived, [&](const PoseSample &s) { got.push_back(s); });
    QObject::connect(udp, &PoseSource::errorOccurred, [&](const QString &e) { errors << e; });
    udp->open();
    ASSERT_TRUE(waitFor([&] { return opened; }));
    ASSERT_NE(udp->boundPort(), 0);
    QUdpSocket bridge;
    // One sample per datagram, the last line without a newline, and one bad datagram.
    for (int i = 0; i < 10; ++i) {
        const std::string line = std::to_string(i * 0.02) + " " + std::to_string(0.03 * i) + " 0.1 0.2";
        bridge.writeDatagram(line.c_str(), qint64(line.size()), QHostAddress::LocalHost, udp->boundPort());
        if (i == 4)
            bridge.writeDatagram("garbage", QHostAddress::LocalHost, udp->boundPort());
    }
    ASSERT_TRUE(waitFor([&] { return got.size() >= 10; }));
    ASSERT_EQ(got.size(), 10u);
    EXPECT_NEAR(got[9].x, 0.27, 1e-9);
    EXPECT_NEAR(got[9].t, 0.18, 1e-9);
    ASSERT_EQ(errors.size(), 1);
    EXPECT_TRUE(errors[0].contains(QLatin1String("line 6"))) << errors[0].toStdString();
    EXPECT_TRUE(errors[0].contains(QLatin1String("127.0.0.1:"))) << errors[0].toStdString();
}
