// SPDX-License-Identifier: GPL-3.0-or-later
// loco-robotd: a robot emulator speaking the LocoStudio robot protocol over
// TCP or a serial line, running received gaits on the core simulator.
#include "plantfactory.h"
#include "posetracker.h"
#include "robotemulator.h"

#include "hardware/linkkey.h"
#include "hardware/linkurl.h"
#include "organism/gridfile.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QHostAddress>
#include <QStandardPaths>

#include <cmath>
#include <cstdio>

namespace {

// Exit codes as the loco CLI: 0 ok, 1 runtime failure, 2 bad input.
constexpr int kRuntimeFailure = 1;
constexpr int kBadInput = 2;

bool share(const QCommandLineParser &parser, const QString &name, double &out)
{
    if (!parser.isSet(name))
        return true;
    bool ok = false;
    out = parser.value(name).toDouble(&ok);
    if (!ok || !(out >= 0 && out <= 1)) {
        std::fprintf(stderr, "loco-robotd: --%s expects a share in [0, 1], got '%s'\n", qPrintable(name),
                     qPrintable(parser.value(name)));
        return false;
    }
    return true;
}

bool integer(const QCommandLineParser &parser, const QString &name, long long low, long long high, long long &out)
{
    if (!parser.isSet(name))
        return true;
    bool ok = false;
    out = parser.value(name).toLongLong(&ok);
    if (!ok || out < low || out > high) {
        std::fprintf(stderr, "loco-robotd: --%s expects an integer in [%lld, %lld], got '%s'\n", qPrintable(name), low,
                     high, qPrintable(parser.value(name)));
        return false;
    }
    return true;
}

constexpr const char *kDefaultListen = "tcp://127.0.0.1:7700"; // loopback unless told otherwise

bool isLoopback(const loco::LinkUrl &url)
{
    if (url.kind != loco::LinkUrl::Kind::Tcp)
        return false; // a serial line is a network too
    if (url.host == QLatin1String("localhost"))
        return true;
    const QHostAddress address(url.host);
    return !address.isNull() && address.isLoopback();
}

// The robot's pairing key: the file given, else one per robot id in the
// user's data directory; made (owner-only) on first start, when its
// pairing code is printed once.
loco::Result<loco::LinkKey> robotKey(const QString &path)
{
    if (QFileInfo::exists(path))
        return loco::LinkKey::load(path);
    if (!QDir().mkpath(QFileInfo(path).absolutePath()))
        return loco::plainError("cannot create " + QFileInfo(path).absolutePath().toStdString());
    const loco::LinkKey key = loco::LinkKey::generate();
    if (auto saved = key.save(path); !saved)
        return saved.error();
    std::fprintf(stderr, "loco-robotd: new pairing key in %s; pairing code (shown once):\n  %s\n"
                         "loco-robotd: pair a studio with: loco pair URL --code CODE\n",
                 qPrintable(path), qPrintable(key.pairingCode()));
    return key;
}

// The tracker the options ask for (docs/pose-source.md), nullopt for none;
// prints the problem and sets `bad` on bad input.
std::optional<loco::TrackerSettings> trackerSettings(const QCommandLineParser &parser, const loco::LinkUrl &link,
                                                     std::uint64_t seed, bool &bad)
{
    const auto fail = [&bad](const std::string &message) {
        std::fprintf(stderr, "loco-robotd: %s\n", message.c_str());
        bad = true;
        return std::nullopt;
    };
    loco::TrackerSettings settings;
    settings.seed = seed;
    if (parser.isSet(QStringLiteral("pose-listen"))) {
        auto url = loco::PoseUrl::parse(parser.value(QStringLiteral("pose-listen")));
        if (!url || url->kind != loco::PoseUrl::Kind::Tcp)
            return fail("--pose-listen expects tcp://HOST:PORT" + (url ? std::string() : ": " + url.error().message));
        settings.listen = *url;
    } else if (parser.isSet(QStringLiteral("tracker"))) {
        // The rule loco trial and the Hardware dock share: the link port + 1.
        settings.listen = link.kind == loco::LinkUrl::Kind::Tcp ? loco::PoseUrl::besideLink(link.host, link.port)
                                                                 : loco::PoseUrl::besideLink(QStringLiteral("127.0.0.1"), 7700);
    }
    if (parser.isSet(QStringLiteral("pose-to"))) {
        auto url = loco::PoseUrl::parse(parser.value(QStringLiteral("pose-to")));
        if (!url || url->kind != loco::PoseUrl::Kind::Udp || url->port == 0)
            return fail("--pose-to expects udp://HOST:PORT with a port" + (url ? std::string() : ": " + url.error().message));
        settings.sendTo = *url;
    }
    const bool wanted = settings.listen || settings.sendTo;
    if (!wanted) {
        for (const char *option : {"pose-rate", "pose-noise"})
            if (parser.isSet(QString::fromLatin1(option)))
                return fail(std::string("--") + option + " without a tracker; add --tracker, --pose-listen or --pose-to");
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("pose-rate"))) {
        bool ok = false;
        settings.rateHz = parser.value(QStringLiteral("pose-rate")).toDouble(&ok);
        if (!ok || !(settings.rateHz >= 20 && settings.rateHz <= 500))
            return fail("--pose-rate expects 20..500 Hz (a trial needs at least 20 samples a second), got '" +
                        parser.value(QStringLiteral("pose-rate")).toStdString() + "'");
    }
    if (parser.isSet(QStringLiteral("pose-noise"))) {
        const QStringList parts = parser.value(QStringLiteral("pose-noise")).split(QLatin1Char(','));
        bool ok1 = false, ok2 = true;
        const double mm = parts[0].toDouble(&ok1);
        const double deg = parts.size() > 1 ? parts[1].toDouble(&ok2) : (mm == 0 ? 0.0 : 0.3);
        if (parts.size() > 2 || !ok1 || !ok2 || !(mm >= 0 && mm <= 100) || !(deg >= 0 && deg <= 30))
            return fail("--pose-noise expects SD_MM[,SD_DEG] (e.g. 2,0.3; 0 for the exact pose), got '" +
                        parser.value(QStringLiteral("pose-noise")).toStdString() + "'");
        settings.positionSd = mm / 1000;
        settings.headingSd = deg * 3.14159265358979323846 / 180;
    }
    return settings;
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("loco-robotd"));
    QCoreApplication::setApplicationVersion(QStringLiteral(LOCO_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Robot emulator: speaks the LocoStudio robot protocol (docs/protocol.md) and runs received gaits on the "
        "simulator. Prints 'listening URL' on stdout once ready."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({
        {QStringLiteral("robot"), QStringLiteral("Robot file (.grid): the organism this robot is."), QStringLiteral("ROBOT")},
        {QStringLiteral("listen"), QStringLiteral("tcp://HOST:PORT (port 0: any free port) or serial:DEVICE[?baud=N]\n"
                                                  "(default tcp://127.0.0.1:7700, loopback only)."),
         QStringLiteral("URL")},
        {QStringLiteral("key-file"), QStringLiteral("The pairing key (64 hex digits); made, owner-only, with its pairing\n"
                                                    "code printed once, if missing (default: one per robot id in the\n"
                                                    "user's data directory)."),
         QStringLiteral("FILE")},
        {QStringLiteral("no-key"), QStringLiteral("Unpaired: obey unsigned frames from anyone who can connect. Loopback\n"
                                                  "TCP only (tests, a studio on the same machine).")},
        {QStringLiteral("id"), QStringLiteral("Robot id reported in hello (default loco-robotd)."), QStringLiteral("ID")},
        {QStringLiteral("heartbeat-timeout"), QStringLiteral("Stop a motion after this many ms without a frame from "
                                                             "its studio (default 1000)."),
         QStringLiteral("MS")},
        {QStringLiteral("drop"), QStringLiteral("Share of frames to drop, each direction (0..1)."), QStringLiteral("P")},
        {QStringLiteral("corrupt"), QStringLiteral("Share of frames to damage (one bit flipped)."), QStringLiteral("P")},
        {QStringLiteral("delay"), QStringLiteral("Share of frames to hold back --delay-ms."), QStringLiteral("P")},
        {QStringLiteral("delay-ms"), QStringLiteral("Delay of held frames (default 50)."), QStringLiteral("MS")},
        {QStringLiteral("disconnect-after"), QStringLiteral("Cut the first connection after receiving N bytes."),
         QStringLiteral("N")},
        {QStringLiteral("fail"), QStringLiteral("Failed modules at start, e.g. 2:stuck=0,4:limp."),
         QStringLiteral("SCENARIO")},
        {QStringLiteral("fail-at"), QStringLiteral("Failures that strike SECONDS (robot time) into each motion, e.g.\n"
                                                   "5:3:stuck=0; repeatable. Only the body breaks: the robot must\n"
                                                   "diagnose it."),
         QStringLiteral("SECONDS:FAILURES")},
        {QStringLiteral("seed"), QStringLiteral("Seed of the fault injection (default 1)."), QStringLiteral("N")},
        {QStringLiteral("quiet"), QStringLiteral("No log on stderr.")},
        {QStringLiteral("engine"), QStringLiteral("The physics the robot runs on: ode (default, the studio's simulator)\n"
                                                  "or mujoco (the MJCF 'loco export mjcf' writes, in MuJoCo).\n"
                                                  "Reported in hello's firmware."),
         QStringLiteral("ENGINE")},
        {QStringLiteral("profile"), QStringLiteral("How this robot differs (docs/robot-profile.md): a JSON of SimConfig\n"
                                                   "fields, per-module gain_scale, torque_scale, mass_scale and\n"
                                                   "servo effects (latency_ms, backlash_rad, deadband_rad,\n"
                                                   "angle_noise_rad, encoder_step_rad; servo_kv for mujoco), e.g.\n"
                                                   "robots/profiles/worn-snake5.json. Default: none, the studio's\n"
                                                   "physics exactly."),
         QStringLiteral("FILE")},
        {QStringLiteral("allow-reset"), QStringLiteral("Take reset requests: the body back to its rest pose, for tests and\n"
                                                       "studies (a real robot cannot put itself back).")},
        {QStringLiteral("tracker"), QStringLiteral("Publish the body's pose as an overhead camera would, on TCP at the\n"
                                                   "link's host and port + 1 (docs/pose-source.md).")},
        {QStringLiteral("pose-listen"), QStringLiteral("Publish the pose on tcp://HOST:PORT (port 0: any free port)."),
         QStringLiteral("URL")},
        {QStringLiteral("pose-to"), QStringLiteral("Send the pose as datagrams to udp://HOST:PORT."), QStringLiteral("URL")},
        {QStringLiteral("pose-rate"), QStringLiteral("Tracker samples per second, 20..500 (default 50)."), QStringLiteral("HZ")},
        {QStringLiteral("pose-noise"), QStringLiteral("Tracker noise, SD_MM[,SD_DEG] (default 2,0.3; 0: exact)."),
         QStringLiteral("SD")},
        {QStringLiteral("time-scale"), QStringLiteral("Robot time runs F times wall time, 1..20 (studies; default 1).\n"
                                                      "Named in hello's firmware; the watchdog stays 1 s of wall time."),
         QStringLiteral("F")},
    });
    parser.process(app);
    if (!parser.isSet(QStringLiteral("robot"))) {
        std::fprintf(stderr, "loco-robotd: usage: loco-robotd --robot ROBOT.grid [--listen URL] (see --help)\n");
        return kBadInput;
    }
    const loco::GridParseResult grid = loco::loadGridFile(parser.value(QStringLiteral("robot")).toStdString());
    if (!grid.ok()) {
        for (const loco::Error &e : grid.errors)
            std::fprintf(stderr, "%s\n", e.toString().c_str());
        return kBadInput;
    }
    const std::string engineText =
        parser.isSet(QStringLiteral("engine")) ? parser.value(QStringLiteral("engine")).toStdString() : "ode";
    const std::optional<loco::Engine> engine = loco::engineFromName(engineText);
    if (!engine) {
        std::fprintf(stderr, "loco-robotd: --engine expects ode or mujoco, got '%s'\n", engineText.c_str());
        return kBadInput;
    }
    if (!loco::engineAvailable(*engine)) {
        std::fprintf(stderr, "loco-robotd: --engine %s: this build has no MuJoCo (Debian libmujoco-dev)\n",
                     engineText.c_str());
        return kBadInput;
    }
    std::optional<loco::RobotProfile> profile;
    if (parser.isSet(QStringLiteral("profile"))) {
        auto loaded = loco::loadRobotProfile(parser.value(QStringLiteral("profile")).toStdString(),
                                             grid.organism.moduleCount());
        if (!loaded) {
            std::fprintf(stderr, "%s\n", loaded.error().toString().c_str());
            return kBadInput;
        }
        profile = std::move(*loaded);
        if (profile->servoKv && *engine == loco::Engine::Ode)
            std::fprintf(stderr, "loco-robotd: %s: servo_kv is the MuJoCo servo's damping; the ode engine ignores it\n",
                         qPrintable(parser.value(QStringLiteral("profile"))));
    }
    const QString listen = parser.isSet(QStringLiteral("listen")) ? parser.value(QStringLiteral("listen"))
                                                                   : QString::fromLatin1(kDefaultListen);
    const auto url = loco::LinkUrl::parse(listen);
    if (!url) {
        std::fprintf(stderr, "loco-robotd: --listen %s\n", url.error().toString().c_str());
        return kBadInput;
    }
    const bool unpaired = parser.isSet(QStringLiteral("no-key"));
    if (unpaired && parser.isSet(QStringLiteral("key-file"))) {
        std::fprintf(stderr, "loco-robotd: --no-key and --key-file contradict each other\n");
        return kBadInput;
    }
    if (unpaired && !isLoopback(*url)) {
        std::fprintf(stderr, "loco-robotd: refusing to listen on %s without a key: anyone who reaches it could move "
                             "the robot; use --key-file (pairing), or listen on 127.0.0.1\n",
                     qPrintable(listen));
        return kBadInput;
    }

    loco::RobotIdentity identity;
    identity.organism = grid.organism;
    // What the studio talks to, in hello: "loco-robotd 0.1.0 (engine mujoco, profile worn-snake5)".
    identity.firmware += std::string(" (engine ") + loco::engineName(*engine) + ", profile "
                         + (profile ? profile->name : std::string("none"));
    if (parser.isSet(QStringLiteral("id")))
        identity.robotId = parser.value(QStringLiteral("id")).toStdString();
    if (!unpaired) {
        const QString keyFile = parser.isSet(QStringLiteral("key-file"))
                                    ? parser.value(QStringLiteral("key-file"))
                                    : QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
                                          QStringLiteral("/loco-robotd/%1.key")
                                              .arg(QString::fromLatin1(QByteArray::fromStdString(identity.robotId).toHex()));
        auto key = robotKey(keyFile);
        if (!key) {
            std::fprintf(stderr, "loco-robotd: %s\n", key.error().toString().c_str());
            return kBadInput;
        }
        identity.key = *key;
    }
    loco::FaultSettings faults;
    long long timeout = identity.heartbeatTimeoutMs, delayMs = faults.delayMs, cut = 0, seed = 1;
    if (!share(parser, QStringLiteral("drop"), faults.drop) || !share(parser, QStringLiteral("corrupt"), faults.corrupt) ||
        !share(parser, QStringLiteral("delay"), faults.delay) ||
        !integer(parser, QStringLiteral("heartbeat-timeout"), 50, 600000, timeout) ||
        !integer(parser, QStringLiteral("delay-ms"), 0, 60000, delayMs) ||
        !integer(parser, QStringLiteral("disconnect-after"), 0, 1LL << 40, cut) ||
        !integer(parser, QStringLiteral("seed"), 0, 1LL << 62, seed))
        return kBadInput;
    double timeScale = 1;
    if (parser.isSet(QStringLiteral("time-scale"))) {
        bool ok = false;
        timeScale = parser.value(QStringLiteral("time-scale")).toDouble(&ok);
        if (!ok || !(timeScale >= 1 && timeScale <= 20)) {
            std::fprintf(stderr, "loco-robotd: --time-scale expects a factor in [1, 20], got '%s'\n",
                         qPrintable(parser.value(QStringLiteral("time-scale"))));
            return kBadInput;
        }
    }
    // The watchdog counts robot time, the studio's heartbeats come in wall
    // time: the timeout scales so a studio's lease lasts as long as ever.
    identity.heartbeatTimeoutMs = static_cast<std::uint32_t>(std::lround(double(timeout) * timeScale));
    identity.timeScale = timeScale;
    // "loco-robotd 0.1.0 (engine ode, profile none, time scale 4)": a studio sees it runs fast.
    if (timeScale != 1)
        identity.firmware += ", time scale " + QString::number(timeScale).toStdString();
    identity.firmware += ")";
    identity.allowReset = parser.isSet(QStringLiteral("allow-reset"));
    bool badTracker = false;
    const auto tracking = trackerSettings(parser, *url, static_cast<std::uint64_t>(seed), badTracker);
    if (badTracker)
        return kBadInput;
    faults.delayMs = static_cast<int>(delayMs);
    faults.disconnectAfter = cut;
    faults.seed = static_cast<std::uint64_t>(seed);
    if (parser.isSet(QStringLiteral("fail"))) {
        const auto scenario = loco::FailureScenario::parse(parser.value(QStringLiteral("fail")).toStdString(),
                                                           grid.organism.moduleCount());
        if (!scenario) {
            std::fprintf(stderr, "--fail:%d: %s\n", scenario.error().column, scenario.error().message.c_str());
            return kBadInput;
        }
        identity.failuresAtStart = *scenario;
    }
    loco::FailSchedule schedule;
    for (const QString &value : parser.values(QStringLiteral("fail-at"))) {
        const auto entry = loco::FailSchedule::parseEntry(value.toStdString(), grid.organism.moduleCount());
        if (!entry) {
            std::fprintf(stderr, "--fail-at:%d: %s\n", entry.error().column, entry.error().message.c_str());
            return kBadInput;
        }
        schedule.add(*entry);
    }

    auto plant = loco::makePlant(*engine, grid.organism, profile);
    if (!plant) {
        std::fprintf(stderr, "loco-robotd: %s\n", plant.error().toString().c_str());
        return kRuntimeFailure;
    }
    loco::RobotEmulator emulator(identity, std::move(*plant), faults, !parser.isSet(QStringLiteral("quiet")));
    emulator.setTimeScale(timeScale);
    emulator.setFailSchedule(schedule);
    if (auto listening = emulator.listen(*url); !listening) {
        std::fprintf(stderr, "loco-robotd: %s\n", listening.error().toString().c_str());
        return kRuntimeFailure;
    }
    std::unique_ptr<loco::PoseTracker> tracker;
    QString poseLine;
    if (tracking) {
        tracker = std::make_unique<loco::PoseTracker>(*tracking);
        if (auto started = tracker->start(); !started) {
            std::fprintf(stderr, "loco-robotd: %s\n", started.error().toString().c_str());
            return kRuntimeFailure;
        }
        emulator.setTracker(tracker.get());
        poseLine = QStringLiteral(" pose ") + tracker->url();
    }
    std::printf("listening %s%s\n", qPrintable(emulator.boundUrl()), qPrintable(poseLine));
    std::fflush(stdout);
    return app.exec();
}
