// SPDX-License-Identifier: GPL-3.0-or-later
// The Hardware dock's "Adapt to failures on the robot" against the real
// robot emulator (loco-robotd) over loopback TCP: the toggle follows the
// document's library, Push uploads the library and turns the robot's
// switching on, off turns it off, and the robot's switch is marked on the
// telemetry plot and named in the status line. Set LOCO_GRAB_DIR to also
// write a PNG of the dock after the switch there.
#include "document/setlibrarycommand.h"
#include "failures/failurepanel.h"
#include "failures/robotdiagnosisview.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"
#include "hardware/hardwarepanel.h"
#include "hardware/telemetryplot.h"

#include "hardware/robotclient.h"
#include "organism/gridfile.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace loco;

namespace {

constexpr int kWaitMs = 15000; // generous: CI runs these under load

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

// One unpaired loco-robotd on 127.0.0.1, any free port; killed with the object.
class Robotd
{
public:
    explicit Robotd(const char *robotName, const QStringList &extra = {})
    {
        m_process.setProgram(QStringLiteral(LOCO_ROBOTD));
        m_process.setArguments(QStringList{QStringLiteral("--robot"),
                                           QStringLiteral(LOCO_SOURCE_DIR "/robots/%1.grid").arg(robotName),
                                           QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                           QStringLiteral("--quiet"), QStringLiteral("--no-key")}
                               + extra);
        m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        m_process.start();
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
    ~Robotd()
    {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
    }
    QString url() const { return m_url; }

private:
    QProcess m_process;
    QString m_url;
};

// A library as the Failures dock builds it, of the travelling wave (a sine
// gait, as the robot's oscillators play): the healthy entry and one per
// stuck module, and the robust gait.
GaitLibrary waveLibrary(const Organism &organism)
{
    GaitLibrary library;
    library.organismName = organism.name();
    library.organismHash = organism.contentHash();
    library.moduleCount = organism.moduleCount();
    const Gait wave = travellingWaveGait(organism);
    library.entries.push_back({FailureScenario(), wave, 1.0, 0.9});
    for (int id = 1; id <= organism.moduleCount(); ++id) {
        FailureScenario s;
        s.set(id, {ModuleHealth::Stuck, 0});
        Gait own = wave;
        own.parameters[0] *= 0.9; // another gait than the healthy one
        own.failures = s;
        library.entries.push_back({s, own, 0.5, 0.6});
    }
    library.robust = wave;
    return library;
}

struct Fixture
{
    QTemporaryDir dir;
    QSettings settings{dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat};
    StudioDocument document;
    std::unique_ptr<HardwarePanel> panel;

    explicit Fixture(const char *organism)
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

} // namespace

class TestHardwareAdaptation : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_home;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY2(QFileInfo::exists(QStringLiteral(LOCO_ROBOTD)), LOCO_ROBOTD);
        QVERIFY(m_home.isValid());
        qputenv("XDG_CONFIG_HOME", m_home.filePath(QStringLiteral("config")).toLocal8Bit());
    }

    // The toggle is there only with a library for this robot; undoing the
    // library greys it again.
    void theToggleFollowsTheDocumentsLibrary()
    {
        Fixture f("snake3");
        QCheckBox *adapt = f.panel->adaptToggle();
        QCOMPARE(adapt->text(), QStringLiteral("Adapt to failures on the robot"));
        QVERIFY(!adapt->isEnabled());
        QVERIFY(adapt->toolTip().contains(QStringLiteral("Build gait library")));
        f.document.undoStack()->push(new SetLibraryCommand(&f.document, waveLibrary(*f.document.organism()),
                                                           [] { return QStringLiteral("Build"); }));
        QVERIFY(adapt->isEnabled());
        f.document.undoStack()->undo();
        QVERIFY(!adapt->isEnabled());
        // Another robot's library does not make it go.
        f.document.setLibrary(waveLibrary(robot("snake5")));
        QVERIFY(!adapt->isEnabled());
        QVERIFY(!f.panel->isAdapting());
    }

    // On: Push uploads the library (the robot checks it and holds it) and
    // turns the robot's switching on; off turns it off. Both acknowledged
    // by the real robot.
    void pushUploadsTheLibraryAndTheToggleReachesTheRobot()
    {
        Robotd robotd("snake3");
        QVERIFY(!robotd.url().isEmpty());
        Fixture f("snake3");
        const GaitLibrary library = waveLibrary(*f.document.organism());
        f.document.setLibrary(library);
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected(), kWaitMs);
        QSignalSpy acked(f.panel->client(), &RobotClient::commandAcked);
        QSignalSpy finished(f.panel->client(), &RobotClient::uploadFinished);

        f.panel->adaptToggle()->setChecked(true);
        QVERIFY(f.panel->isAdapting());
        QTRY_VERIFY_WITH_TIMEOUT(acked.contains(QVariantList{QVariant::fromValue(MessageType::SetAdaptation)}), kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->pushButton()->isEnabled(), kWaitMs);
        acked.clear();

        QTest::mouseClick(f.panel->pushButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QStringLiteral("Pushed the gait library (4 gait")),
                 qPrintable(f.panel->statusText()));
        QVERIFY2(f.panel->gaitText().contains(QStringLiteral("On the robot: gait library (4 gait")),
                 qPrintable(f.panel->gaitText()));
        // The robot took the library, not the current gait: its hash is the bundle's.
        QTRY_VERIFY_WITH_TIMEOUT(acked.contains(QVariantList{QVariant::fromValue(MessageType::SetAdaptation)}), kWaitMs);
        QVERIFY(f.panel->robotGait());
        QVERIFY(f.panel->startButton()->isEnabled());

        acked.clear();
        f.panel->adaptToggle()->setChecked(false);
        QVERIFY(!f.panel->isAdapting());
        QTRY_VERIFY_WITH_TIMEOUT(acked.contains(QVariantList{QVariant::fromValue(MessageType::SetAdaptation)}), kWaitMs);
        QVERIFY2(f.panel->statusText().contains(QStringLiteral("no longer switches")), qPrintable(f.panel->statusText()));
        // Off: Push is the plain gait again.
        finished.clear();
        QTest::mouseClick(f.panel->pushButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
        QVERIFY2(f.panel->gaitText().contains(QStringLiteral("On the robot: wave")), qPrintable(f.panel->gaitText()));
    }

    // A module breaks mid-walk on the emulator (--fail-at): the robot
    // diagnoses it, switches to the library's gait for it by itself, and
    // the dock marks the switch on the plot and names the gait; the
    // Failures dock shows the robot's diagnosis until the link ends.
    void theRobotsSwitchIsMarkedAndNamed()
    {
        Robotd robotd("snake3", {QStringLiteral("--fail-at"), QStringLiteral("2:2:stuck=0")});
        QVERIFY(!robotd.url().isEmpty());
        Fixture f("snake3");
        f.document.setLibrary(waveLibrary(*f.document.organism()));
        FailurePanel failures(&f.document);
        connect(f.panel.get(), &HardwarePanel::diagnosisReceived, &failures, &FailurePanel::setRobotDiagnosis);
        connect(f.panel.get(), &HardwarePanel::diagnosisCleared, &failures, &FailurePanel::clearRobotDiagnosis);
        f.panel->adaptToggle()->setChecked(true);
        f.connectTo(robotd.url());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->isConnected() && f.panel->pushButton()->isEnabled(), kWaitMs);
        QSignalSpy finished(f.panel->client(), &RobotClient::uploadFinished);
        QTest::mouseClick(f.panel->pushButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->startButton()->isEnabled(), kWaitMs);
        QTest::mouseClick(f.panel->startButton(), Qt::LeftButton);

        // Bounded: the failure strikes 2 s into the motion.
        QTRY_VERIFY_WITH_TIMEOUT(f.panel->switchCount() > 0, 3 * kWaitMs);
        QCOMPARE(f.panel->switchText(), QStringLiteral("playing library gait for 2:stuck=0"));
        QVERIFY2(f.panel->statusText().contains(QStringLiteral("playing library gait for 2:stuck=0")),
                 qPrintable(f.panel->statusText()));
        QVERIFY(f.panel->telemetryPlot()->switchMarks().contains(QStringLiteral("library 2:stuck=0")));
        QTRY_VERIFY_WITH_TIMEOUT(failures.diagnosisView()->diagnosis().has_value(), kWaitMs);
        QVERIFY2(failures.diagnosisView()->text().startsWith(QStringLiteral("Robot: module 2 stuck at")),
                 qPrintable(failures.diagnosisView()->text()));
        if (const QByteArray dir = qgetenv("LOCO_GRAB_DIR"); !dir.isEmpty()) {
            f.panel->show();
            QTest::qWait(1500); // a second of curves after the switch
            f.panel->telemetryPlot()->replotNow();
            QVERIFY(f.panel->grab().save(QDir(QString::fromLocal8Bit(dir)).filePath(QStringLiteral("hardware-switch.png"))));
        }
        // The robot's diagnosis becomes the document's failures in one step.
        QTest::mouseClick(failures.diagnosisView()->adoptButton(), Qt::LeftButton);
        QCOMPARE(f.document.failures().failures().size(), std::size_t(1));
        QCOMPARE(f.document.failures().failure(2).health, ModuleHealth::Stuck);

        QTest::mouseClick(f.panel->stopButton(), Qt::LeftButton);
        f.panel->disconnectFromRobot();
        QTRY_VERIFY_WITH_TIMEOUT(!f.panel->isConnected(), kWaitMs);
        QVERIFY(!failures.diagnosisView()->diagnosis());
        QVERIFY(f.panel->switchText().isEmpty());
    }
};

QTEST_MAIN(TestHardwareAdaptation)
#include "test_hardwareadaptation.moc"
