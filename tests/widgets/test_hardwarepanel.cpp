// SPDX-License-Identifier: GPL-3.0-or-later
// Hardware panel against the real robot emulator (loco-robotd) over
// loopback TCP: connect, organism check, push, start, telemetry against
// the simulation, emergency stop, a refused gait, a robot that dies
// mid-session, a streamed nonlinear gait, and faults in the failure panel.
// Set LOCO_GRAB_DIR to also write a PNG of the panel with live curves there.
#include "failures/failurepanel.h"
#include "document/wavegait.h"
#include "hardware/hardwarepanel.h"
#include "hardware/setpointstreamer.h"
#include "hardware/telemetryplot.h"
#include "document/projectfile.h"
#include "document/studiodocument.h"

#include "cpg/cpg.h"
#include "hardware/pairingstore.h"
#include "hardware/robotclient.h"
#include "organism/gridfile.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <cmath>
#include <memory>

using namespace loco;

namespace {

constexpr int kWaitMs = 15000; // generous: CI runs these under sanitizers and load

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

// One loco-robotd on 127.0.0.1, any free port; killed with the object.
// Quiet, unless given a file for its log (its stderr).
class Robotd
{
public:
    explicit Robotd(const char *robotName, const QStringList &extra = {}, const QString &logFile = {})
    {
        m_process.setProgram(QStringLiteral(LOCO_ROBOTD));
        m_process.setArguments(QStringList{QStringLiteral("--robot"),
                                           QStringLiteral(LOCO_SOURCE_DIR "/robots/%1.grid").arg(robotName),
                                           QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0")} +
                               (logFile.isEmpty() ? QStringList{QStringLiteral("--quiet")} : QStringList()) + extra +
                               // Unpaired unless the test gives the robot a key.
                               (extra.contains(QStringLiteral("--key-file")) ? QStringList()
                                                                              : QStringList{QStringLiteral("--no-key")}));
        if (logFile.isEmpty())
            m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        else
            m_process.setStandardErrorFile(logFile); // a file: nobody need read a pipe while the test waits
        m_process.start();
        // It prints "listening URL" once it accepts connections.
        QElapsedTimer clock;
        clock.start();
        QByteArray out;
        while (clock.elapsed() < kWaitMs && !out.contains('\n') && m_process.state() != QProcess::NotRunning) {
            m_process.waitForReadyRead(100);
            out += m_process.readAll();
        }
        const QString line = QString::fromUtf8(out).trimmed();
        if (line.startsWith(QLatin1String("listening ")))
            m_url = line.mid(10);
    }
    ~Robotd() { kill(); }

    QString url() const { return m_url; }
    void kill()
    {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
    }

private:
    QProcess m_process;
    QString m_url;
};

// A panel with its own settings file, its document and a snake5 wave gait.
struct Fixture
{
    QTemporaryDir dir;
    QSettings settings{dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat};
    StudioDocument document;
    std::unique_ptr<HardwarePanel> panel;

    explicit Fixture(const char *organism = "snake5")
    {
        const Organism o = robot(organism);
        document.setOrganism(o);
        document.addGait({QStringLiteral("wave"), travellingWaveGait(o)});
        document.setCurrentGait(0);
        panel = std::make_unique<HardwarePanel>(&document, settings);
        panel->resize(700, 800);
    }
    void connectTo(const QString &url)
    {
        panel->urlBox()->setCurrentText(url);
        QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
    }
};

bool anyVisibleData(TelemetryPlot *plot, int moduleId)
{
    return plot->commandedGraph(moduleId)->dataCount() > 0 && plot->actualGraph(moduleId)->dataCount() > 0;
}

bool anyCommandedAbove(const Telemetry &t, double rad)
{
    return std::any_of(t.modules.begin(), t.modules.end(),
                       [rad](const ModuleTelemetry &m) { return std::abs(m.commanded) > rad; });
}

} // namespace

class TestHardwarePanel : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_home;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY2(QFileInfo::exists(QStringLiteral(LOCO_ROBOTD)), LOCO_ROBOTD);
        // Pairings go to a scratch home, never the user's.
        QVERIFY(m_home.isValid());
        qputenv("XDG_CONFIG_HOME", m_home.filePath(QStringLiteral("config")).toLocal8Bit());
    }

    // An unpaired robot is named as such. A keyed one: the studio says to
    // use Pair… and sends nothing the robot would refuse (Push, Start and
    // Stop wait for the pairing); a wrong code is called a wrong code; Pair…
    // with the code the robot printed makes the push go.
    void pairingFromThePanel()
    {
        {
            Robotd open("snake5");
            Fixture f;
            f.connectTo(open.url());
            QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
            QVERIFY2(f.panel->statusText().contains(QLatin1String("unpaired robot")), qPrintable(f.panel->statusText()));
            QVERIFY(!f.panel->pairButton()->isEnabled());
        }
        const QString keyFile = m_home.filePath(QStringLiteral("robot.key"));
        Robotd robotd("snake5", {QStringLiteral("--key-file"), keyFile});
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QLatin1String("only from paired studios")), qPrintable(f.panel->statusText()));
        QVERIFY(f.panel->pairButton()->isEnabled());
        // Push: the studio's Pair… button, not the command line's `loco pair`.
        QVERIFY(!f.panel->pushButton()->isEnabled());
        QVERIFY2(f.panel->pushButton()->toolTip().contains(QStringLiteral("Pair…")), qPrintable(f.panel->pushButton()->toolTip()));
        QVERIFY(!f.panel->stopButton()->isEnabled());
        f.panel->pushCurrentGait();
        QVERIFY2(f.panel->statusText().contains(QStringLiteral("choose Pair…")), qPrintable(f.panel->statusText()));
        QVERIFY2(!f.panel->statusText().contains(QLatin1String("loco pair")), qPrintable(f.panel->statusText()));
        QTest::qWait(300); // an upload, had one gone, would be refused by now
        QVERIFY2(!f.panel->statusText().contains(QLatin1String("loco pair")), qPrintable(f.panel->statusText()));
        QVERIFY(!f.panel->robotGait());

        f.panel->pairWith(QString(64, QLatin1Char('0')));
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->statusText().startsWith(QLatin1String("Wrong code:")), kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QLatin1String("did not accept this pairing code")),
                 qPrintable(f.panel->statusText()));
        for (const char *jargon : {"signature", "replayed", "session", "auth-check"})
            QVERIFY2(!f.panel->statusText().contains(QLatin1String(jargon)), qPrintable(f.panel->statusText()));
        QVERIFY(!PairingStore().key("loco-robotd")); // a refused code is not kept
        QVERIFY(!f.panel->pushButton()->isEnabled()); // still unpaired
        QFile key(keyFile);
        QVERIFY(key.open(QIODevice::ReadOnly));
        f.panel->pairWith(QString::fromLatin1(key.readLine()).trimmed());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->statusText().contains(QLatin1String("Paired with")), kWaitMs);
        QVERIFY(PairingStore().key("loco-robotd").has_value());
        QVERIFY(QFile(PairingStore().path()).permissions() ==
                (QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadUser | QFileDevice::WriteUser));
        QTRY_VERIFY(f.panel->pushButton()->isEnabled());
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
    }

    // A studio connected to a keyed robot it has not paired with watches
    // it; it holds no lease, so it sends no heartbeats the robot would
    // refuse and log (once 241 lines in a minute). Nor does one whose stored
    // pairing is stale, after the robot's first refusal. What the robot logs
    // of refused frames is a handful of lines, however long the link stays.
    void anUnpairedStudioDoesNotFillTheRobotsLog()
    {
        const QString keyFile = m_home.filePath(QStringLiteral("watched.key"));
        const QString log = m_home.filePath(QStringLiteral("watched.log"));
        Robotd robotd("snake5", {QStringLiteral("--key-file"), keyFile, QStringLiteral("--id"), QStringLiteral("watched")},
                      log);
        QVERIFY(!robotd.url().isEmpty());
        constexpr int kSeconds = 3; // fifteen heartbeats' worth
        const auto refusalsLogged = [&log] {
            QFile file(log);
            if (!file.open(QIODevice::ReadOnly))
                return QStringList{QStringLiteral("no log")};
            return QString::fromUtf8(file.readAll()).split(QLatin1Char('\n')).filter(QLatin1String("refused"));
        };
        for (const bool stale : {false, true}) {
            if (stale) {
                QVERIFY(PairingStore().setKey("watched", LinkKey::generate()).ok()); // not the robot's key
            }
            Fixture f;
            f.connectTo(robotd.url());
            QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
            QCOMPARE(f.panel->client()->pairingMissing(), !stale);
            QTest::qWait(kSeconds * 1000);
            QVERIFY(f.panel->isConnected());
            QVERIFY(f.panel->lastTelemetry().robotTimeUs > 0); // it did watch meanwhile
            const QStringList refused = refusalsLogged();
            QVERIFY2(refused.size() <= (stale ? 2 : 0),
                     qPrintable(QStringLiteral("%1 refusals logged in %2 s:\n").arg(refused.size()).arg(kSeconds) +
                                refused.join(QLatin1Char('\n'))));
            qInfo("%s studio: loco-robotd logged %d refusals in %d s", stale ? "a stale pairing's" : "an unpaired",
                  int(refused.size()), kSeconds);
        }
    }

    void pushStartTelemetryEmergencyStop()
    {
        Robotd robotd("snake5");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        f.panel->show();
        QVERIFY(QTest::qWaitForWindowActive(f.panel.get()));
        QVERIFY(!f.panel->emergencyStopAction()->isEnabled());
        QVERIFY(!f.panel->pushButton()->isEnabled());
        QSignalSpy connection(f.panel.get(), &HardwarePanel::connectionChanged);

        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        QCOMPARE(connection.count(), 1);
        QCOMPARE(f.settings.value(QLatin1String(HardwarePanel::kUrlKey)).toString(), robotd.url());
        QVERIFY2(f.panel->statusText().contains(robotd.url()), qPrintable(f.panel->statusText()));
        QVERIFY(f.panel->robotInfoText().contains(QLatin1String("loco-robotd")));
        QVERIFY(f.panel->robotInfoText().contains(QLatin1String("Modules: 5")));
        QVERIFY(f.panel->robotInfoText().contains(QLatin1String("snake5")));
        QVERIFY(f.panel->organismMatches());
        QVERIFY2(f.panel->organismCheckText().contains(QLatin1String("matches")),
                 qPrintable(f.panel->organismCheckText()));
        QVERIFY(f.panel->emergencyStopAction()->isEnabled());
        QVERIFY(f.panel->pushButton()->isEnabled());
        QVERIFY(!f.panel->startButton()->isEnabled()); // nothing pushed yet
        QVERIFY(!f.panel->startButton()->toolTip().isEmpty());

        QTest::mouseClick(f.panel->pushButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QLatin1String("Pushed")), qPrintable(f.panel->statusText()));
        QCOMPARE(f.panel->pushProgress()->value(), f.panel->pushProgress()->maximum());
        QVERIFY(f.panel->pushProgress()->maximum() > 1);
        // The simulator's own run of the wave, for the comparison.
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->telemetryPlot()->simulationSampleCount() > 100, kWaitMs);
        QVERIFY(f.panel->telemetryPlot()->simulatedGraph(3)->dataCount() > 100);

        QVERIFY(f.panel->startButton()->isEnabled());
        QTest::mouseClick(f.panel->startButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Running), kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->telemetryPlot()->robotSampleCount() >= 10, kWaitMs);
        for (int id = 1; id <= 5; ++id)
            QVERIFY(anyVisibleData(f.panel->telemetryPlot(), id));
        // The wave moves the hinges: some commanded angle is away from 0.
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(f.panel->lastTelemetry().modules.at(0).commanded) > 0.05, kWaitMs);
        QVERIFY(!f.panel->pushButton()->isEnabled()); // not while it moves

        // One module only; the others are hidden.
        f.panel->telemetryPlot()->setVisibleModule(2);
        QVERIFY(f.panel->telemetryPlot()->actualGraph(2)->visible());
        QVERIFY(!f.panel->telemetryPlot()->actualGraph(1)->visible());
        QVERIFY(!f.panel->telemetryPlot()->simulatedGraph(4)->visible());
        f.panel->telemetryPlot()->setVisibleModule(0);
        QVERIFY(f.panel->telemetryPlot()->actualGraph(1)->visible());
        for (const char *suffix : {"png", "svg", "pdf"}) {
            const QString path = f.dir.filePath(QStringLiteral("telemetry.%1").arg(QLatin1String(suffix)));
            QVERIFY(f.panel->telemetryPlot()->exportTo(path, 640, 400));
            QVERIFY(QFileInfo(path).size() > 0);
        }

        if (qEnvironmentVariableIsSet("LOCO_GRAB_DIR")) {
            QTest::qWait(3000); // a few seconds of curves
            f.panel->telemetryPlot()->replotNow();
            QVERIFY(f.panel->grab().save(qEnvironmentVariable("LOCO_GRAB_DIR") + QStringLiteral("/hardwarepanel.png")));
        }

        // Esc is the emergency stop.
        QTest::keyClick(f.panel.get(), Qt::Key_Escape);
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::EStopped), kWaitMs);
        QCOMPARE(f.panel->lastTelemetry().stopReason, std::uint8_t(StopReason::Emergency));
        QVERIFY2(f.panel->robotStateText().contains(QLatin1String("emergency-stopped")),
                 qPrintable(f.panel->robotStateText()));
        QVERIFY(f.panel->emergencyStopAction()->isEnabled());
        QVERIFY(!f.panel->startButton()->isEnabled());
        QVERIFY(f.panel->startButton()->toolTip().contains(QLatin1String("Stop")));
        // Stop clears it; the gait can run again.
        QTest::mouseClick(f.panel->stopButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Idle), kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->startButton()->isEnabled(), kWaitMs);

        QTest::mouseClick(f.panel->connectButton(), Qt::LeftButton);
        QVERIFY(!f.panel->isConnected());
        QCOMPARE(connection.count(), 2);
        QVERIFY(!f.panel->emergencyStopAction()->isEnabled());
        QVERIFY(!f.panel->pushButton()->isEnabled());
        QVERIFY(f.panel->statusText().contains(QLatin1String("Disconnected from")));
        QVERIFY(f.panel->robotInfoText().contains(QLatin1String("No robot")));

        // The URL is remembered for the next panel.
        HardwarePanel again(&f.document, f.settings);
        QCOMPARE(again.urlBox()->currentText(), robotd.url());
    }

    // With no gait chosen the view plays the built-in travelling wave; the
    // panel names it and pushes exactly that gait.
    void theBuiltInWaveIsTheCurrentGaitWhenNoneIsChosen()
    {
        Robotd robotd("snake5");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        f.document.setCurrentGait(-1);
        QVERIFY2(f.panel->gaitText().contains(QStringLiteral("Travelling wave (built in)")), qPrintable(f.panel->gaitText()));
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        QVERIFY(f.panel->pushButton()->isEnabled());
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        QCOMPARE(f.panel->robotGait()->parameters, travellingWaveGait(*f.document.organism()).parameters);
        QVERIFY2(f.panel->gaitText().contains(QStringLiteral("On the robot: Travelling wave (built in)")),
                 qPrintable(f.panel->gaitText()));
    }

    // The built-in wave goes to the robot, and into the comparison run, with
    // the document's physics (the firmware's dt is the same); and another
    // project opened afterwards starts with an empty telemetry plot, not
    // with the last robot run and its heading (issue 24).
    void theWaveCarriesTheDocumentsPhysicsAndAnotherProjectClearsThePlot()
    {
        Robotd robotd("snake5");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        f.document.setCurrentGait(-1);
        OptimizerSettings physics = f.document.settings();
        physics.request.sim.dt = 0.005;
        physics.request.sim.gain = 7.5;
        f.document.setSettings(physics);
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        QCOMPARE(f.panel->robotGait()->config.dt, 0.005);
        QCOMPARE(f.panel->robotGait()->config.gain, 7.5);
        QVERIFY(f.panel->robotGait()->config == f.document.playedScene()->config);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->telemetryPlot()->simulationSampleCount() > 100, kWaitMs);
        QVERIFY2(f.panel->telemetryPlot()->title().contains(QStringLiteral("Travelling wave (built in)")),
                 qPrintable(f.panel->telemetryPlot()->title()));
        f.panel->startGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->telemetryPlot()->robotSampleCount() >= 10, kWaitMs);
        f.panel->stopGait();
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Idle), kWaitMs);

        // T6: another project, opened while the snake is still connected.
        StudioDocument other;
        other.setOrganism(robot("cross"));
        const QString t6 = f.dir.filePath(QStringLiteral("T6.locoproj"));
        QVERIFY(!ProjectFile::save(other, t6));
        QVERIFY(!ProjectFile::load(t6, f.document));
        QCOMPARE(f.panel->telemetryPlot()->robotSampleCount(), 0);
        QCOMPARE(f.panel->telemetryPlot()->simulationSampleCount(), 0);
        QCOMPARE(f.panel->telemetryPlot()->title(), QStringLiteral("Telemetry"));
        for (int id = 1; id <= 5; ++id)
            QVERIFY(!anyVisibleData(f.panel->telemetryPlot(), id) && f.panel->telemetryPlot()->simulatedGraph(id)->dataCount() == 0);
        QVERIFY(f.panel->isConnected()); // the link stays
        QTest::qWait(300);
        QCOMPARE(f.panel->telemetryPlot()->simulationSampleCount(), 0); // no stale comparison arrives later
    }

    void anotherOrganismIsRefused()
    {
        Robotd robotd("cross");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f("snake5");
        f.connectTo(QStringLiteral("tcp//nowhere"));
        QVERIFY2(f.panel->statusText().contains(QLatin1String("Not a robot link")), qPrintable(f.panel->statusText()));
        QVERIFY(!f.panel->isConnected());
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        QVERIFY(!f.panel->organismMatches());
        const QString check = f.panel->organismCheckText();
        QVERIFY2(check.contains(QLatin1String("cross")) && check.contains(QLatin1String("snake5")), qPrintable(check));
        QVERIFY(!f.panel->pushButton()->isEnabled());
        QVERIFY2(f.panel->pushButton()->toolTip().contains(QLatin1String("not the document's organism")),
                 qPrintable(f.panel->pushButton()->toolTip()));
        QVERIFY(f.panel->emergencyStopAction()->isEnabled());

        // The document becomes the cross, but its gait is still the snake's:
        // the robot itself refuses it, and says why.
        f.document.setOrganism(robot("cross"));
        QVERIFY(f.panel->organismMatches());
        QVERIFY(f.panel->pushButton()->isEnabled());
        QVERIFY(f.panel->pushButton()->toolTip().contains(QLatin1String("refuse")));
        QTest::mouseClick(f.panel->pushButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->statusText().contains(QLatin1String("refused")), kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QLatin1String("snake5")), qPrintable(f.panel->statusText()));
        QVERIFY(!f.panel->robotGait());
        QVERIFY(f.panel->isConnected());

        // The panel keeps working: the cross's own wave goes through and runs.
        f.document.setCurrentGait(f.document.addGait({QStringLiteral("cross wave"), travellingWaveGait(robot("cross"))}));
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->pushButton()->isEnabled(), kWaitMs);
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        f.panel->startGait();
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Running), kWaitMs);
        f.panel->stopGait();
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Idle), kWaitMs);
        f.panel->disconnectFromRobot();
    }

    void deadRobotIsReportedWithoutStallingTheGui()
    {
        auto robotd = std::make_unique<Robotd>("snake5");
        const QString url = robotd->url();
        QVERIFY(!url.isEmpty());
        Fixture f;
        f.connectTo(url);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        f.panel->startGait();
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Running), kWaitMs);

        // A timer on the GUI thread: the longest gap between its ticks is
        // how long the GUI stalled.
        QTimer ticker;
        QElapsedTimer sinceTick;
        qint64 worstGapMs = 0;
        QObject::connect(&ticker, &QTimer::timeout, &ticker, [&] {
            worstGapMs = std::max(worstGapMs, sinceTick.restart());
        });
        QStringList statuses;
        bool stopReachableWhileReconnecting = false;
        QObject::connect(f.panel.get(), &HardwarePanel::statusChanged, f.panel.get(), [&](const QString &s) {
            statuses << s;
            if (s.contains(QLatin1String("Reconnecting")) && f.panel->emergencyStopAction()->isEnabled())
                stopReachableWhileReconnecting = true;
        });
        QSignalSpy connection(f.panel.get(), &HardwarePanel::connectionChanged);
        sinceTick.start();
        ticker.start(10);

        robotd->kill();
        QTRY_VERIFY_WITH_TIMEOUT(connection.count() == 1, kWaitMs);
        ticker.stop();
        QCOMPARE(connection.at(0).at(0).toBool(), false);
        QVERIFY(!f.panel->isConnected());
        // It says the link dropped mid-gait, and what the robot was last told.
        const QString status = f.panel->statusText();
        QVERIFY2(status.startsWith(QLatin1String("The link to the robot was lost at")) && status.contains(url)
                     && status.contains(QStringLiteral("while “wave” was running"))
                     && status.contains(QStringLiteral("last told: start “wave”")),
                 qPrintable(status));
        QVERIFY2(statuses.filter(QStringLiteral("Reconnecting")).size() >= 1, qPrintable(statuses.join('\n')));
        QVERIFY(stopReachableWhileReconnecting);
        QVERIFY2(worstGapMs < 500, qPrintable(QString::number(worstGapMs)));
        QVERIFY(!f.panel->emergencyStopAction()->isEnabled());
        QVERIFY(f.panel->connectButton()->isEnabled());
        qInfo("GUI thread: longest gap between 10 ms ticks while the robot died: %lld ms", worstGapMs);
    }

    void nonlinearGaitStreamsSetpoints()
    {
        Robotd robotd("snake5");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        // The middle of every bound: coupled oscillators that do move.
        const Organism o = robot("snake5");
        std::vector<double> p;
        for (const ParameterSpec &s : cpgParameterSpecs(CpgKind::Nonlinear, o.moduleCount()))
            p.push_back((s.lower + s.upper) / 2);
        f.document.setCurrentGait(f.document.addGait({QStringLiteral("coupled"), gaitFor(o, CpgKind::Nonlinear, p)}));
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        f.panel->pushCurrentGait();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->robotGait().has_value(), kWaitMs);
        QCOMPARE(f.panel->robotGait()->kind, CpgKind::Nonlinear);
        QVERIFY(f.panel->startButton()->toolTip().contains(QLatin1String("streamed")));
        f.panel->startGait();
        QElapsedTimer streaming;
        streaming.start();
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Streaming), kWaitMs);
        QVERIFY(f.panel->streamer()->isStreaming());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->streamer()->setpointsSent() >= 40, kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->telemetryPlot()->robotSampleCount() >= 10, kWaitMs);
        // The robot follows what we stream (the oscillators' amplitude
        // grows from 0 first).
        QTRY_VERIFY_WITH_TIMEOUT(anyCommandedAbove(f.panel->lastTelemetry(), 0.02), kWaitMs);
        QCOMPARE(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Streaming));
        qInfo("streamed %lld setpoints in %.2f s (asked %.0f Hz); robot buffer underruns %u",
              f.panel->streamer()->setpointsSent(), streaming.elapsed() / 1000.0, f.panel->streamer()->rateHz(),
              f.panel->lastTelemetry().streamUnderruns);
        f.panel->stopGait();
        QVERIFY(!f.panel->streamer()->isStreaming());
        QTRY_COMPARE_WITH_TIMEOUT(f.panel->lastTelemetry().state, std::uint8_t(RobotState::Idle), kWaitMs);
        f.panel->disconnectFromRobot();
    }

    void robotFaultsReachTheFailurePanel()
    {
        Robotd robotd("snake5", {QStringLiteral("--fail"), QStringLiteral("3:limp")});
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        FailurePanel failures(&f.document);
        QObject::connect(f.panel.get(), &HardwarePanel::robotFaultsChanged, &failures, &FailurePanel::setRobotFaults);
        auto *table = failures.findChild<QTableWidget *>();
        QVERIFY(table && table->columnCount() == 4);
        QSignalSpy faults(f.panel.get(), &HardwarePanel::robotFaultsChanged);

        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(table->item(2, 3)->text() == QLatin1String("disabled"), kWaitMs);
        QVERIFY(table->item(0, 3)->text().isEmpty());
        const auto last = faults.last().at(0).value<std::map<int, QString>>();
        QCOMPARE(last.count(3), 1u);

        f.panel->disconnectFromRobot();
        QVERIFY(table->item(2, 3)->text().isEmpty());
    }
};

QTEST_MAIN(TestHardwarePanel)
#include "test_hardwarepanel.moc"
