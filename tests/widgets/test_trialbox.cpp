// SPDX-License-Identifier: GPL-3.0-or-later
// The Hardware dock's trials against the real loco-robotd with its tracker
// over loopback TCP: the read-out "robot … m, simulator … m: … %" after a
// run, its mark on the telemetry plot, the measured Δx in the document as
// an undo step, and the put-back dialog for a robot that takes no reset.
#include "document/gaitresults.h"
#include "document/studiodocument.h"
#include "hardware/hardwarepanel.h"
#include "hardware/telemetryplot.h"
#include "hardware/trialbox.h"

#include "gait/gait.h"
#include "organism/gridfile.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace loco;

namespace {

constexpr int kWaitMs = 20000;

// loco-robotd with a tracker on 127.0.0.1, any free ports; killed with the object.
class Robotd
{
public:
    explicit Robotd(const QStringList &extra)
    {
        m_process.setProgram(QStringLiteral(LOCO_ROBOTD));
        m_process.setArguments(QStringList{QStringLiteral("--robot"), QStringLiteral(LOCO_SOURCE_DIR "/robots/snake5.grid"),
                                           QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                           QStringLiteral("--pose-listen"), QStringLiteral("tcp://127.0.0.1:0"),
                                           QStringLiteral("--quiet"), QStringLiteral("--no-key")} +
                               extra);
        m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        m_process.start();
        QElapsedTimer clock;
        clock.start();
        QByteArray out;
        while (clock.elapsed() < kWaitMs && !out.contains('\n') && m_process.state() != QProcess::NotRunning) {
            m_process.waitForReadyRead(100);
            out += m_process.readAll();
        }
        // "listening URL pose URL"
        const QStringList words = QString::fromUtf8(out).trimmed().split(QLatin1Char(' '));
        if (words.size() == 4 && words[0] == QLatin1String("listening")) {
            m_url = words[1];
            m_poseUrl = words[3];
        }
    }
    ~Robotd()
    {
        m_process.kill();
        m_process.waitForFinished(5000);
    }
    QString url() const { return m_url; }
    QString poseUrl() const { return m_poseUrl; }

private:
    QProcess m_process;
    QString m_url, m_poseUrl;
};

// A panel with its own settings and a document holding the snake5 reference gait.
struct Fixture
{
    QTemporaryDir dir;
    QSettings settings{dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat};
    StudioDocument document;
    Gait gait;
    std::unique_ptr<HardwarePanel> panel;

    Fixture()
    {
        document.setOrganism(loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism);
        auto loaded = loadGaitFile(LOCO_SOURCE_DIR "/tests/data/reference-gaits/snake5.json");
        if (loaded)
            gait = *loaded;
        document.addGait({QStringLiteral("reference"), gait});
        document.setCurrentGait(0);
        panel = std::make_unique<HardwarePanel>(&document, settings);
        panel->resize(700, 1000);
    }
    // Connects, pushes the gait and sets the trial's pose source and seconds.
    bool ready(const Robotd &robotd, double seconds)
    {
        panel->urlBox()->setCurrentText(robotd.url());
        QTest::mouseClick(panel->connectButton(), Qt::LeftButton);
        if (!QTest::qWaitFor([&] { return panel->isConnected() && panel->pushButton()->isEnabled(); }, kWaitMs))
            return false;
        QTest::mouseClick(panel->pushButton(), Qt::LeftButton);
        if (!QTest::qWaitFor([&] { return panel->robotGait().has_value(); }, kWaitMs))
            return false;
        panel->trialBox()->poseField()->setText(robotd.poseUrl());
        panel->trialBox()->secondsBox()->setValue(seconds);
        return QTest::qWaitFor([&] { return panel->trialBox()->trialButton()->isEnabled(); }, kWaitMs);
    }
    std::optional<double> recordedDx() const
    {
        const GaitResults *r = document.results(gaitKey(gait));
        return r && r->robot ? std::optional<double>(r->robot->dx) : std::nullopt;
    }
};

const QRegularExpression kReadOut(QStringLiteral("^robot (-?\\d+\\.\\d\\d) m, simulator (-?\\d+\\.\\d\\d) m: (-?\\d+) %$"));

} // namespace

class TestTrialBox : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QLocale::setDefault(QLocale::c()); }

    // A robot started with --allow-reset: Trial resets, runs, and reads out
    // what the tracker measured beside the simulator's prediction.
    void readOutAfterATrialOnAResettableRobot()
    {
        Robotd robotd({QStringLiteral("--allow-reset")});
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        QVERIFY(f.ready(robotd, 3));
        QCOMPARE(f.panel->trialBox()->readOut(), QStringLiteral("No trial yet."));
        QVERIFY(!f.recordedDx());
        QTest::mouseClick(f.panel->trialBox()->trialButton(), Qt::LeftButton);
        QVERIFY(f.panel->trialBox()->isRunning());
        QVERIFY(QTest::qWaitFor([&] { return kReadOut.match(f.panel->trialBox()->readOut()).hasMatch(); }, kWaitMs));
        QVERIFY(!f.panel->trialBox()->putBackDialog()); // the robot reset itself
        const auto m = kReadOut.match(f.panel->trialBox()->readOut());
        const double robot = m.captured(1).toDouble(), simulator = m.captured(2).toDouble();
        // The snake5 reference gait walks 0.12 m in 3 s in the simulator; the
        // ODE robot without a profile is that simulator (CliTrial's tolerance).
        QCOMPARE(simulator, 0.12);
        QVERIFY2(std::abs(robot - simulator) <= 0.015, qPrintable(f.panel->trialBox()->readOut()));
        QVERIFY(std::abs(m.captured(3).toInt() - 100) <= 12);
        // Marked on the telemetry plot, which shows the run.
        QCOMPARE(f.panel->telemetryPlot()->trialMark(), f.panel->trialBox()->readOut());
        QVERIFY(f.panel->telemetryPlot()->robotSampleCount() > 20);
        // Recorded in the document as one undo step, as the manual button does.
        const auto dx = f.recordedDx();
        QVERIFY(dx);
        QVERIFY(std::abs(*dx - robot) <= 0.005 + 1e-9);
        f.document.undoStack()->undo();
        QVERIFY(!f.recordedDx());
        f.document.undoStack()->redo();
        QCOMPARE(f.recordedDx(), dx);
        QVERIFY(f.panel->statusText().contains(QLatin1String("Trial done")));
    }

    // A robot that takes no reset: the dock asks the user to put it back,
    // and runs once confirmed.
    void putBackDialogForARobotWithoutReset()
    {
        Robotd robotd({});
        QVERIFY(!robotd.url().isEmpty());
        Fixture f;
        QVERIFY(f.ready(robotd, 1));
        QTest::mouseClick(f.panel->trialBox()->trialButton(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return f.panel->trialBox()->putBackDialog() != nullptr; }, kWaitMs));
        QVERIFY(!f.panel->statusText().contains(QLatin1String("refused"))); // the dock asks instead of complaining
        QMessageBox *dialog = f.panel->trialBox()->putBackDialog();
        QVERIFY(dialog->text().contains(QLatin1String("start mark")));
        dialog->button(QMessageBox::Ok)->click();
        QVERIFY(QTest::qWaitFor([&] { return kReadOut.match(f.panel->trialBox()->readOut()).hasMatch(); }, kWaitMs));
        QVERIFY(f.recordedDx());
        // The next trial asks at once, without trying a reset again.
        QTest::mouseClick(f.panel->trialBox()->trialButton(), Qt::LeftButton);
        QVERIFY(QTest::qWaitFor([&] { return f.panel->trialBox()->putBackDialog() != nullptr; }, 2000));
        f.panel->trialBox()->putBackDialog()->button(QMessageBox::Cancel)->click();
        QVERIFY(QTest::qWaitFor([&] { return !f.panel->trialBox()->isRunning(); }, kWaitMs));
        QVERIFY(f.panel->statusText().contains(QLatin1String("cancelled")));
    }
};

QTEST_MAIN(TestTrialBox)
#include "test_trialbox.moc"
