// SPDX-License-Identifier: GPL-3.0-or-later
// Hardware ▸ Refine on robot… against the real loco-robotd (MuJoCo engine,
// reset requests, its tracker) over loopback TCP: the dialog plots every
// trial, Stop and Resume go on with the same run, and the refined gait goes
// into the document as one undoable step with its trials recorded.
#include "document/studiodocument.h"
#include "languageswitcher.h"
#include "mainwindow.h"
#include "refine/refinedialog.h"
#include "refine/refineplot.h"

#include "gait/gait.h"
#include "organism/gridfile.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QSettings>
#include <QTemporaryDir>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTest>

using namespace loco;

namespace {

constexpr int kWaitMs = 60000; // a few trials of real time, on a loaded machine

// One loco-robotd for snake5 on 127.0.0.1 with its tracker; killed with the object.
class Robotd
{
public:
    Robotd()
    {
        m_process.setProgram(QStringLiteral(LOCO_ROBOTD));
        m_process.setArguments({QStringLiteral("--robot"), QStringLiteral(LOCO_SOURCE_DIR "/robots/snake5.grid"),
                                QStringLiteral("--listen"), QStringLiteral("tcp://127.0.0.1:0"), QStringLiteral("--no-key"),
                                QStringLiteral("--quiet"), QStringLiteral("--engine"), QStringLiteral("mujoco"),
                                QStringLiteral("--allow-reset"), QStringLiteral("--tracker")});
        m_process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        m_process.start();
        QElapsedTimer clock;
        clock.start();
        QByteArray out;
        while (clock.elapsed() < 15000 && !out.contains('\n') && m_process.state() != QProcess::NotRunning) {
            m_process.waitForReadyRead(100);
            out += m_process.readAll();
        }
        // "listening URL pose URL"
        const QStringList words = QString::fromUtf8(out).trimmed().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (words.size() >= 4 && words[0] == QLatin1String("listening") && words[2] == QLatin1String("pose")) {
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
    QString m_url;
    QString m_poseUrl;
};

// A document with snake5 and the reference gait at half amplitude.
void fillDocument(StudioDocument &document)
{
    document.setOrganism(loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism);
    Result<Gait> gait = loadGaitFile(LOCO_SOURCE_DIR "/tests/data/reference-gaits/snake5.json");
    QVERIFY(gait);
    for (int i = 0; i < gait->moduleCount; ++i)
        gait->parameters[std::size_t(3 * i + 1)] *= 0.5;
    document.addGait({QStringLiteral("half"), *gait});
}

void setUp(RefineDialog &dialog, const Robotd &robotd, int trials)
{
    dialog.robotEdit()->setText(robotd.url());
    dialog.trackerEdit()->setText(robotd.poseUrl());
    dialog.resetBox()->setChecked(true);
    dialog.trialsBox()->setValue(trials);
    dialog.secondsBox()->setValue(1.5);
}

int recordLines(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? int(file.readAll().count('\n')) : -1;
}

} // namespace

class TestRefineDialog : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theHardwareMenuOpensItForTheSelectedGaitOnly()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        LanguageSwitcher languages;
        MainWindow window(settings, languages);
        auto *action = window.findChild<QAction *>(QStringLiteral("RefineOnRobotAction"));
        QVERIFY(action);
        action->trigger(); // no gait yet: nothing to refine
        QVERIFY(!window.findChild<RefineDialog *>());
        fillDocument(*window.document());
        window.document()->setCurrentGait(int(window.document()->gaits().size()) - 1);
        action->trigger();
        auto *dialog = window.findChild<RefineDialog *>();
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QVERIFY(dialog->windowTitle().contains(QStringLiteral("half")));
        QVERIFY(dialog->startButton()->isEnabled());
    }

    void plotsEveryTrialAndAddsTheRefinedGaitAsOneUndoableStep()
    {
        Robotd robotd;
        QVERIFY(!robotd.url().isEmpty());
        StudioDocument document;
        fillDocument(document);
        RefineDialog dialog(&document, 0, QString());
        setUp(dialog, robotd, 4);
        QSignalSpy ended(&dialog, &RefineDialog::runEnded);
        QVERIFY(dialog.startButton()->isEnabled());
        QVERIFY(!dialog.addButton()->isEnabled());
        dialog.startButton()->click();
        QVERIFY(ended.wait(kWaitMs));
        QCOMPARE(dialog.trialsDone(), 4);
        QCOMPARE(dialog.plot()->trialCount(), 4);
        QCOMPARE(recordLines(dialog.recordPath()), 1 + 4);
        QVERIFY(!dialog.resumeButton()->isEnabled()); // the budget is spent

        QVERIFY(dialog.addButton()->isEnabled());
        const std::size_t before = document.gaits().size();
        dialog.addButton()->click();
        QCOMPARE(document.gaits().size(), before + 1);
        const NamedGait &added = document.gaits().back();
        QCOMPARE(added.name, QStringLiteral("half (refined)"));
        QVERIFY(added.gait.refinement.has_value());
        QCOMPARE(int(added.gait.refinement->trials.size()), 4);
        QCOMPARE(added.gait.refinement->robot, robotd.url().toStdString());
        QCOMPARE(added.gait.refinement->trials[std::size_t(added.gait.refinement->bestTrial)].fitness,
                 dialog.plot()->bestFitness());
        QCOMPARE(document.currentGait(), int(before));
        QVERIFY(!dialog.addButton()->isEnabled()); // once per run
        document.undoStack()->undo();
        QCOMPARE(document.gaits().size(), before);
    }

    void stopThenResumeGoesOnWithTheSameRun()
    {
        Robotd robotd;
        QVERIFY(!robotd.url().isEmpty());
        StudioDocument document;
        fillDocument(document);
        RefineDialog dialog(&document, 0, QString());
        setUp(dialog, robotd, 4);
        QSignalSpy ended(&dialog, &RefineDialog::runEnded);
        dialog.startButton()->click();
        // Stop during the second trial.
        QTRY_VERIFY_WITH_TIMEOUT(dialog.trialsDone() >= 1, kWaitMs);
        QVERIFY(dialog.stopButton()->isEnabled());
        dialog.stopButton()->click();
        QVERIFY(ended.count() == 1 || ended.wait(kWaitMs));
        const int stoppedAt = dialog.trialsDone();
        QVERIFY(stoppedAt >= 1 && stoppedAt < 4);
        QCOMPARE(dialog.plot()->trialCount(), stoppedAt);
        QVERIFY(dialog.resumeButton()->isEnabled());
        QVERIFY(dialog.addButton()->isEnabled()); // the best so far may be kept
        dialog.resumeButton()->click();
        QVERIFY(ended.wait(kWaitMs));
        QCOMPARE(dialog.trialsDone(), 4);
        QCOMPARE(dialog.plot()->trialCount(), 4);
        QCOMPARE(recordLines(dialog.recordPath()), 1 + 4);
    }

    void resumesARecordInANewDialogWithoutRerunningItsTrials()
    {
        Robotd robotd;
        QVERIFY(!robotd.url().isEmpty());
        StudioDocument document;
        fillDocument(document);
        QString record;
        {
            RefineDialog dialog(&document, 0, QString());
            setUp(dialog, robotd, 2);
            QSignalSpy ended(&dialog, &RefineDialog::runEnded);
            dialog.startButton()->click();
            QVERIFY(ended.wait(kWaitMs));
            QCOMPARE(dialog.trialsDone(), 2);
            record = dialog.recordPath();
        }
        QCOMPARE(recordLines(record), 1 + 2);
        RefineDialog dialog(&document, 0, QString());
        dialog.trackerEdit()->setText(robotd.poseUrl());
        dialog.resetBox()->setChecked(true);
        dialog.trialsBox()->setValue(4);
        QSignalSpy ended(&dialog, &RefineDialog::runEnded);
        QVERIFY(dialog.resumeFromRecord(record));
        QCOMPARE(dialog.robotEdit()->text(), robotd.url()); // from the record
        QVERIFY(ended.wait(kWaitMs));
        QCOMPARE(dialog.trialsDone(), 4);
        QCOMPARE(dialog.plot()->trialCount(), 4); // the 2 replayed ones are plotted too
        QCOMPARE(recordLines(record), 1 + 4);     // only 2 more were run and appended

        // A record of another gait is refused, naming it.
        document.addGait({QStringLiteral("other"), document.gaits().front().gait});
        NamedGait other = document.gaits().back();
        other.gait.parameters[0] *= 0.9;
        document.addGait(other);
        RefineDialog wrong(&document, int(document.gaits().size()) - 1, robotd.url());
        QVERIFY(!wrong.resumeFromRecord(record));
        QVERIFY(wrong.startButton()->isEnabled());
    }
};

QTEST_MAIN(TestRefineDialog)
#include "test_refinedialog.moc"
