// SPDX-License-Identifier: GPL-3.0-or-later
// Robot link security against the real loco-robotd over loopback: only a
// paired client moves the robot; unsigned, wrongly signed and replayed
// frames are refused and the robot does not move; one controller at a
// time, whose lease is its heartbeat; any client can emergency-stop; an
// unpaired robot listens only on loopback; a protocol 1 peer is told why.
#include "robotdrunner.h"

#include "hardware/framedecoder.h"
#include "hardware/linkkey.h"
#include "hardware/messages.h"
#include "hardware/pairingstore.h"

#include <QElapsedTimer>
#include <QCoreApplication>
#include <QProcess>
#include <QTcpSocket>
#include <QUrl>

#include <functional>

using namespace loco;
using namespace loco::hwtest;

namespace {

const QString kTo = QStringLiteral("--to");

QString robotFile(const QString &name)
{
    return kSourceDir + QStringLiteral("/robots/%1.grid").arg(name);
}

QString waveGait(const QTemporaryDir &dir)
{
    const QString path = dir.filePath(QStringLiteral("wave.json"));
    const LocoRun r = runLoco({QStringLiteral("gait"), QStringLiteral("wave"), robotFile(QStringLiteral("snake5")),
                               QStringLiteral("--out"), path});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return path;
}

QString state(const QString &url)
{
    return robotInfo(url).value(QStringLiteral("state")).toString();
}

// A client speaking frames by hand: sends exactly what a test builds
// (signed, unsigned, replayed, damaged) and reads the answers, with a
// bounded wait.
class RawClient
{
public:
    explicit RawClient(const QString &url, std::optional<LinkKey> key = std::nullopt) : m_key(std::move(key))
    {
        // Sockets want an application object; one for the whole test program.
        static int argc = 1;
        static char name[] = "test_hw_linksecurity";
        static char *argv[] = {name, nullptr};
        static const QCoreApplication app(argc, argv);
        const QUrl u(url);
        m_socket.connectToHost(u.host(), quint16(u.port()));
        m_connected = m_socket.waitForConnected(5000);
    }
    bool connected() const { return m_connected; }

    // hello-request → hello; the session nonce for our signatures.
    std::optional<Hello> hello(std::uint8_t version = protocol::kVersion)
    {
        Frame f = encodeMessage(HelloRequest{0x1234, "raw test client"}, m_seq++);
        f.version = version;
        const auto reply = request(f);
        if (!reply)
            return std::nullopt;
        auto h = decodeHello(*reply);
        if (h)
            m_nonce = h->sessionNonce;
        return h;
    }
    // The frame signed with the next counter (when we have a key).
    Frame signedFrame(Frame f)
    {
        f.seq = m_seq++;
        if (m_key)
            m_key->sign(f, m_nonce, ++m_counter);
        return f;
    }
    void sendBytes(const std::vector<std::uint8_t> &bytes)
    {
        m_socket.write(reinterpret_cast<const char *>(bytes.data()), qint64(bytes.size()));
        m_socket.flush();
    }
    // Sends `f` and returns the answer to it (ack or nack, or hello).
    std::optional<Frame> request(const Frame &f) { return requestBytes(encodeFrame(f), f.seq); }
    std::optional<Frame> requestBytes(const std::vector<std::uint8_t> &bytes, std::uint32_t seq)
    {
        sendBytes(bytes);
        QElapsedTimer clock;
        clock.start();
        while (clock.elapsed() < 5000) {
            for (const Frame &f : m_pending) {
                if (inReplyTo(f) == seq)
                    return f;
            }
            m_pending.clear();
            if (!m_socket.waitForReadyRead(100))
                continue;
            const QByteArray in = m_socket.readAll();
            for (DecodeEvent &e : m_decoder.feed(std::span(reinterpret_cast<const std::uint8_t *>(in.data()),
                                                           std::size_t(in.size()))))
                if (e.ok)
                    m_pending.push_back(std::move(e.frame));
        }
        return std::nullopt;
    }
    static std::uint32_t inReplyTo(const Frame &f)
    {
        if (auto a = decodeAck(f))
            return a->inReplyTo;
        if (auto n = decodeNack(f))
            return n->inReplyTo;
        if (auto h = decodeHello(f))
            return h->inReplyTo;
        if (f.version == protocol::kOldVersion && f.payload.size() >= 4) // a protocol 1 nack
            return std::uint32_t(f.payload[0]) | std::uint32_t(f.payload[1]) << 8 | std::uint32_t(f.payload[2]) << 16 |
                   std::uint32_t(f.payload[3]) << 24;
        return 0;
    }
    std::uint32_t nextSeq() const { return m_seq; }

private:
    QTcpSocket m_socket;
    bool m_connected = false;
    std::optional<LinkKey> m_key;
    std::uint64_t m_nonce = 0;
    std::uint64_t m_counter = 0;
    std::uint32_t m_seq = 1;
    FrameDecoder m_decoder;
    std::vector<Frame> m_pending;
};

LinkKey keyOf(const Robotd &robotd)
{
    const auto key = LinkKey::load(robotd.keyFile());
    EXPECT_TRUE(key) << key.error().toString();
    return key.valueOr(LinkKey::generate());
}

// loco with arguments, calling `meanwhile` every 100 ms until it ends: a
// controller keeping its lease however long the other program takes to
// start (a loaded machine took longer than the 400 ms lease).
LocoRun runLocoWhile(const QStringList &arguments, const std::function<void()> &meanwhile)
{
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.start(QStringLiteral(LOCO_BIN), arguments);
    if (!process.waitForStarted(30000)) {
        ADD_FAILURE() << "cannot start loco";
        return {};
    }
    QElapsedTimer clock;
    clock.start();
    while (!process.waitForFinished(100) && clock.elapsed() < 30000)
        meanwhile();
    if (process.state() != QProcess::NotRunning) {
        ADD_FAILURE() << "loco " << arguments.join(QLatin1Char(' ')).toStdString() << " did not finish";
        process.kill();
        process.waitForFinished(5000);
        return {};
    }
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

Frame startFrame()
{
    return encodeMessage(Start{StartMode::Oscillators, 0, 0}, 0);
}

std::optional<Nack> nackOf(const std::optional<Frame> &reply)
{
    return reply ? decodeNack(*reply) : std::nullopt;
}

} // namespace

// Unpaired: push, start and set-failed refused, saying why, and the robot
// stays idle; telemetry (robot-info) and the emergency stop still work.
TEST(LinkSecurity, AnUnpairedClientCannotMoveTheRobot)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--key-file"), robotd.keyFile()}));
    const QString gait = waveGait(dir);
    LocoRun r = runLoco({QStringLiteral("push"), gait, kTo, robotd.url(), QStringLiteral("--start")});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(r.err.contains(QLatin1String("unsigned upload-begin"))) << r.err.toStdString();
    // The command line says what to do in its own words.
    EXPECT_TRUE(r.err.contains(QStringLiteral("loco pair %1").arg(robotd.url()))) << r.err.toStdString();
    r = runLoco({QStringLiteral("set-failed"), QStringLiteral("2:limp"), kTo, robotd.url()});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(r.err.contains(QLatin1String("paired studios"))) << r.err.toStdString();

    RawClient raw(robotd.url());
    ASSERT_TRUE(raw.connected());
    const auto hello = raw.hello();
    ASSERT_TRUE(hello);
    EXPECT_TRUE(hello->signaturesRequired);
    const auto refused = nackOf(raw.request(raw.signedFrame(startFrame())));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::SignatureRequired);
    EXPECT_EQ(state(robotd.url()), QStringLiteral("idle"));
    EXPECT_TRUE(robotd.log().contains(QLatin1String("refused:"))) << robotd.log().toStdString();
    // Any peer can always stop it.
    const auto estop = raw.request(encodeEmpty(MessageType::EmergencyStop, raw.nextSeq()));
    ASSERT_TRUE(estop);
    EXPECT_TRUE(decodeAck(*estop));
    EXPECT_EQ(state(robotd.url()), QStringLiteral("estopped"));
}

// Paired: the same push and start succeed; a start captured from the link
// and replayed, or signed with one bit flipped, is refused.
TEST(LinkSecurity, PairedClientsMoveItAndForgedFramesAreRefused)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.startPaired({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                    QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0")}));
    const QString gait = waveGait(dir);
    LocoRun r = runLoco({QStringLiteral("push"), gait, kTo, robotd.url()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    r = runLoco({QStringLiteral("set-failed"), QStringLiteral("none"), kTo, robotd.url()});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();

    std::vector<std::uint8_t> captured;
    std::uint32_t capturedSeq = 0;
    {
        RawClient a(robotd.url(), keyOf(robotd));
        ASSERT_TRUE(a.hello());
        const Frame start = a.signedFrame(startFrame());
        captured = encodeFrame(start);
        capturedSeq = start.seq;
        const auto reply = a.request(start);
        ASSERT_TRUE(reply && decodeAck(*reply)) << (nackOf(reply) ? nackOf(reply)->message : "no answer");
        EXPECT_EQ(state(robotd.url()), QStringLiteral("running"));
        const auto stop = a.request(a.signedFrame(encodeEmpty(MessageType::Stop, 0)));
        ASSERT_TRUE(stop && decodeAck(*stop));
    }
    QElapsedTimer clock;
    clock.start();
    while (state(robotd.url()) != QLatin1String("idle") && clock.elapsed() < 5000)
        QThread::msleep(50);
    ASSERT_EQ(state(robotd.url()), QStringLiteral("idle"));

    // The captured start, replayed on a new link: another session, so its signature no longer holds.
    RawClient b(robotd.url());
    ASSERT_TRUE(b.hello());
    auto refused = nackOf(b.requestBytes(captured, capturedSeq));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::BadSignature) << refused->message;
    EXPECT_EQ(state(robotd.url()), QStringLiteral("idle"));

    // Signed right but for one flipped signature bit.
    RawClient c(robotd.url(), keyOf(robotd));
    const auto session = c.hello();
    ASSERT_TRUE(session);
    Frame forged = c.signedFrame(startFrame());
    forged.mac[5] ^= 0x10;
    refused = nackOf(c.request(forged));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::BadSignature);
    // ... and a frame whose counter does not increase.
    Frame first = c.signedFrame(encodeEmpty(MessageType::AuthCheck, 0));
    ASSERT_TRUE(decodeAck(*c.request(first)));
    Frame again = encodeEmpty(MessageType::AuthCheck, c.nextSeq() + 5);
    keyOf(robotd).sign(again, session->sessionNonce, first.counter); // a new seq, an old counter
    refused = nackOf(c.request(again));
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->reason, NackReason::Replayed) << refused->message;
    EXPECT_EQ(state(robotd.url()), QStringLiteral("idle"));
    EXPECT_TRUE(robotd.log().contains(QLatin1String("bad signature"))) << robotd.log().toStdString();
}

// One controller: a second paired client cannot push or start while the
// first runs a gait, is told who controls it, but its emergency stop stops
// the robot; a silent controller's lease ends at the heartbeat timeout.
TEST(LinkSecurity, OneControllerAtATimeAndAnyoneCanStopIt)
{
    QTemporaryDir dir;
    Robotd robotd;
    ASSERT_TRUE(robotd.startPaired({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")),
                                    QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                    QStringLiteral("--heartbeat-timeout"), QStringLiteral("400")}));
    const QString gait = waveGait(dir);
    ASSERT_EQ(runLoco({QStringLiteral("push"), gait, kTo, robotd.url()}).exitCode, 0);

    RawClient a(robotd.url(), keyOf(robotd));
    ASSERT_TRUE(a.hello());
    ASSERT_TRUE(decodeAck(*a.request(a.signedFrame(startFrame()))));
    const auto heartbeat = [&] {
        a.sendBytes(encodeFrame(a.signedFrame(encodeMessage(Heartbeat{1}, 0))));
    };
    heartbeat();
    // Another paired studio: refused, naming the controller.
    LocoRun r = runLocoWhile({QStringLiteral("push"), gait, kTo, robotd.url()}, heartbeat);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(r.err.contains(QLatin1String("controlled by raw test client since robot time"))) << r.err.toStdString();
    r = runLocoWhile({QStringLiteral("robot-info"), kTo, robotd.url(), QStringLiteral("--json")}, heartbeat);
    EXPECT_EQ(QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("state")).toString(),
              QStringLiteral("running"));
    r = runLocoWhile({QStringLiteral("stop"), kTo, robotd.url(), QStringLiteral("--emergency")}, heartbeat);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(state(robotd.url()), QStringLiteral("estopped"));
    ASSERT_TRUE(decodeAck(*a.request(a.signedFrame(encodeEmpty(MessageType::Stop, 0))))); // clears the e-stop

    // The lease: the controller starts again, then falls silent (no heartbeats).
    QElapsedTimer clock;
    clock.start();
    while (state(robotd.url()) != QLatin1String("idle") && clock.elapsed() < 5000)
        QThread::msleep(50);
    ASSERT_TRUE(decodeAck(*a.request(a.signedFrame(startFrame()))));
    clock.restart();
    while (state(robotd.url()) == QLatin1String("running") && clock.elapsed() < 5000)
        QThread::msleep(20);
    const qint64 expiredAfter = clock.elapsed();
    EXPECT_LT(expiredAfter, 2000);
    EXPECT_GE(expiredAfter, 300); // the documented 400 ms, less our polling
    const QString info = robotd.log();
    EXPECT_TRUE(info.contains(QLatin1String("watchdog"))) << info.toStdString();
    clock.restart();
    while (state(robotd.url()) != QLatin1String("idle") && clock.elapsed() < 5000)
        QThread::msleep(50);
    // Freed: another studio may now start it.
    r = runLoco({QStringLiteral("push"), gait, kTo, robotd.url(), QStringLiteral("--start"), QStringLiteral("--seconds"),
                 QStringLiteral("0.5")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    std::cout << "lease expired " << expiredAfter << " ms after the controller's last frame (timeout 400 ms)" << std::endl;
}

// A wrong pairing code is called that, in plain words, and nothing is stored.
TEST(LinkSecurity, AWrongPairingCodeIsSaidToBeWrong)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--key-file"), robotd.keyFile(),
                              QStringLiteral("--id"), QStringLiteral("wrong-code-robot")}));
    const LocoRun r = runLoco({QStringLiteral("pair"), robotd.url(), QStringLiteral("--code"), QString(64, QLatin1Char('7'))});
    EXPECT_EQ(r.exitCode, 2) << r.err.toStdString();
    EXPECT_TRUE(r.err.startsWith(QStringLiteral("loco pair: wrong code: %1 did not accept this pairing code").arg(robotd.url())))
        << r.err.toStdString();
    for (const char *jargon : {"signature", "replayed", "session", "auth-check"})
        EXPECT_FALSE(r.err.contains(QLatin1String(jargon))) << jargon << ": " << r.err.toStdString();
    EXPECT_FALSE(PairingStore().key("wrong-code-robot"));
    // The robot's log says it too.
    EXPECT_TRUE(robotd.log().contains(QLatin1String("wrong pairing code"))) << robotd.log().toStdString();
}

// Watching a keyed robot without its key: telemetry works, the robot's
// log stays clean (no heartbeats it would refuse), and the command line
// says how to pair.
TEST(LinkSecurity, AnUnpairedWatcherSendsNothingTheRobotRefuses)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--key-file"), robotd.keyFile()}));
    const LocoRun r = runLoco({QStringLiteral("telemetry"), kTo, robotd.url(), QStringLiteral("--seconds"),
                               QStringLiteral("2")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_GT(r.out.count(QLatin1Char('\n')), 10) << r.out.toStdString(); // it did watch
    EXPECT_TRUE(r.err.contains(QStringLiteral("loco pair %1").arg(robotd.url()))) << r.err.toStdString();
    EXPECT_FALSE(robotd.log().contains(QLatin1String("refused"))) << robotd.log().toStdString();
}

// A peer that keeps sending what the robot refuses costs its log one line
// for the first refusal and one that counts the rest, not a line each.
TEST(LinkSecurity, RepeatedRefusalsAreLoggedOnceThenCounted)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--key-file"), robotd.keyFile()}));
    constexpr int kHeartbeats = 100;
    {
        RawClient raw(robotd.url());
        ASSERT_TRUE(raw.hello());
        for (int i = 0; i < kHeartbeats; ++i)
            raw.sendBytes(encodeFrame(encodeMessage(Heartbeat{std::uint64_t(i)}, raw.nextSeq() + std::uint32_t(i))));
        // Answered after every heartbeat before it was handled.
        const auto last = raw.request(encodeMessage(TelemetryRequest{0}, raw.nextSeq() + kHeartbeats));
        ASSERT_TRUE(last && decodeAck(*last));
    } // gone: the robot writes what it counted
    QElapsedTimer clock;
    clock.start();
    while (!robotd.log().contains(QLatin1String(" gone")) && clock.elapsed() < 5000)
        QThread::msleep(20);
    const QStringList refused = robotd.log().split(QLatin1Char('\n')).filter(QLatin1String("refused"));
    ASSERT_EQ(refused.size(), 2) << robotd.log().toStdString();
    EXPECT_TRUE(refused[0].contains(QLatin1String("unsigned heartbeat"))) << refused[0].toStdString();
    EXPECT_TRUE(refused[1].contains(QStringLiteral("%1 more heartbeat frames like it").arg(kHeartbeats - 1)))
        << refused[1].toStdString();
}

TEST(LinkSecurity, AnUnpairedRobotListensOnlyOnLoopback)
{
    testsupport::ProcessRun run = testsupport::runBounded(
        QStringLiteral(LOCO_ROBOTD),
        {QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
         QStringLiteral("tcp://0.0.0.0:0"), QStringLiteral("--no-key")},
        10000, kSourceDir);
    EXPECT_TRUE(run.exitedNormally);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(QString::fromUtf8(run.err).contains(QLatin1String("without a key"))) << run.err.toStdString();
}

TEST(LinkSecurity, AProtocol1PeerIsToldWhy)
{
    Robotd robotd;
    ASSERT_TRUE(robotd.start({QStringLiteral("--robot"), robotFile(QStringLiteral("snake5")), QStringLiteral("--listen"),
                              QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--quiet")}));
    RawClient old(robotd.url());
    ASSERT_TRUE(old.connected());
    Frame hello = encodeMessage(HelloRequest{1, "old studio"}, 1);
    hello.version = protocol::kOldVersion;
    const auto reply = old.request(hello);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->version, protocol::kOldVersion);
    Frame asCurrent = *reply;
    asCurrent.version = protocol::kVersion;
    const auto nack = decodeNack(asCurrent);
    ASSERT_TRUE(nack);
    EXPECT_NE(nack->message.find("protocol 1 peer: pairing required"), std::string::npos) << nack->message;
}
