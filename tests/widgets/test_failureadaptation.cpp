// SPDX-License-Identifier: GPL-3.0-or-later
// The Failures dock's parts for failure adaptation: the robot's diagnosis
// and the action that adopts it as an undo step, the gait library built in
// the background on a tiny budget (stored in the document, resumed after a
// cancel) and the failure map's library columns. Set LOCO_GRAB_DIR to also
// write a PNG of the dock with a diagnosis and a library there.
#include "failures/failuremapplot.h"
#include "failures/failurepanel.h"
#include "failures/gaitlibrarydialog.h"
#include "failures/gaitlibraryjob.h"
#include "failures/librarymatrix.h"
#include "failures/robotdiagnosisview.h"
#include "document/studiodocument.h"

#include "organism/gridfile.h"

#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>

#include <cmath>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

FailureScenario scenario(const char *text)
{
    return *FailureScenario::parse(text, 0);
}

Diagnosis stuckModule3()
{
    Diagnosis d;
    d.robotTimeUs = 6'100'000;
    d.modules.push_back({3, static_cast<std::uint8_t>(ModuleHealth::Stuck), 0.02f, 5'400'000, 5'900'000});
    return d;
}

// A small document: snake3, 2 s evaluations, so a library of a few dozen
// evaluations per scenario takes seconds.
void smallSnake(StudioDocument &doc)
{
    doc.setOrganism(robot("snake3"));
    OptimizerSettings settings = doc.settings();
    settings.request.seconds = 2.0;
    doc.setSettings(settings);
    doc.undoStack()->clear();
}

// Waits for one of the dialog's end signals, bounded.
bool waitForEnd(GaitLibraryDialog &dialog, QSignalSpy &finished, QSignalSpy &stopped)
{
    for (int i = 0; i < 1200 && finished.isEmpty() && stopped.isEmpty(); ++i)
        QTest::qWait(100);
    return !finished.isEmpty() || !stopped.isEmpty() || !dialog.isBuilding();
}

} // namespace

class TestFailureAdaptation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    // "Robot: module 3 stuck at 0.02 rad since 5.4 s"; the button makes it
    // the document's failures as one undo step; undo restores the user's.
    void theRobotsDiagnosisIsShownAndAdoptedAsAnUndoStep()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        doc.setFailures(scenario("1:limp"));
        doc.undoStack()->clear();
        FailurePanel panel(&doc);
        panel.show();
        RobotDiagnosisView *view = panel.diagnosisView();
        QVERIFY(!view->isVisible()); // no robot has said anything

        panel.setRobotDiagnosis(stuckModule3());
        QVERIFY(view->isVisible());
        QCOMPARE(view->text(), QStringLiteral("Robot: module 3 stuck at 0.02 rad since 5.4 s"));
        QVERIFY(view->adoptButton()->isEnabled());
        QCOMPARE(view->adoptButton()->text(), QStringLiteral("Use the robot's diagnosis"));

        QTest::mouseClick(view->adoptButton(), Qt::LeftButton);
        QCOMPARE(doc.failures(), scenario("3:stuck=0.02"));
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("robot's diagnosis")));
        // The module's row shows it, as any failure the user marks.
        QCOMPARE(panel.stateEditor(3)->currentIndex(), 1);
        QVERIFY(!view->adoptButton()->isEnabled()); // already what plays

        doc.undoStack()->undo();
        QCOMPARE(doc.failures(), scenario("1:limp"));
        QVERIFY(view->adoptButton()->isEnabled());

        // Limp and weak modules say so; a robot with nothing wrong says that.
        Diagnosis two = stuckModule3();
        two.modules.push_back({1, static_cast<std::uint8_t>(ModuleHealth::Limp), 0, 12'000'000, 12'400'000});
        two.modules.push_back({5, static_cast<std::uint8_t>(ModuleHealth::Weak), 0.4f, 13'000'000, 13'500'000});
        panel.setRobotDiagnosis(two);
        QVERIFY(view->text().contains(QStringLiteral("Robot: module 1 limp since 12.0 s")));
        QVERIFY(view->text().contains(QStringLiteral("Robot: module 5 weak (40 % of its torque left) since 13.0 s")));
        QCOMPARE(RobotDiagnosisView::scenarioOf(two), scenario("1:limp,3:stuck=0.02,5:weak=0.4"));
        panel.setRobotDiagnosis(Diagnosis{20'000'000, {}});
        QVERIFY(view->text().contains(QStringLiteral("every module follows")));

        // A robot of another shape may name modules this one lacks: only
        // the ones the document has are taken.
        Diagnosis other = stuckModule3();
        other.modules.push_back({7, static_cast<std::uint8_t>(ModuleHealth::Limp), 0, 1'000'000, 1'500'000});
        panel.setRobotDiagnosis(other);
        view->adopt();
        QCOMPARE(doc.failures(), scenario("3:stuck=0.02"));

                // The link ended: nothing of the robot's stays.
        panel.clearRobotDiagnosis();
        QVERIFY(!view->isVisible());
        QVERIFY(view->text().isEmpty());
    }

    // Build gait library…: on snake3 with a tiny budget the document gets
    // the healthy entry, one per stuck module and the robust gait, as one
    // undo step, with a progress row per scenario; the map then shows the
    // library's gait beside the healthy and robust gait.
    void theLibraryIsBuiltIntoTheDocumentAndMapped()
    {
        StudioDocument doc;
        smallSnake(doc);
        FailurePanel panel(&doc);
        panel.setEvaluationThreads(2);
        QVERIFY(panel.buildLibraryButton()->isEnabled());
        GaitLibraryDialog *dialog = panel.libraryDialog();
        dialog->setEvaluationsPerScenario(24);
        dialog->setSeed(3);
        QSignalSpy finished(dialog, &GaitLibraryDialog::buildFinished);
        QSignalSpy stopped(dialog, &GaitLibraryDialog::buildStopped);
        QVERIFY(dialog->build());
        QVERIFY(dialog->isBuilding());
        QCOMPARE(dialog->buildButton()->text(), QStringLiteral("Cancel"));
        QVERIFY(waitForEnd(*dialog, finished, stopped));
        QVERIFY2(stopped.isEmpty(), qPrintable(dialog->statusText()));
        QCOMPARE(finished.count(), 1);

        QVERIFY(doc.libraryFits());
        const GaitLibrary &library = *doc.library();
        QCOMPARE(library.entries.size(), std::size_t(4));
        QVERIFY(library.entries[0].scenario.isHealthy());
        QCOMPARE(library.entries[3].scenario, scenario("3:stuck=0"));
        QVERIFY(library.robust);
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("gait library")));

        // One row per scenario, the robust gait and the scoring; each gait's
        // row shows its evaluations and its best fitness.
        QTableWidget *table = dialog->progressTable();
        QCOMPARE(table->rowCount(), 6);
        QCOMPARE(table->item(3, 0)->text(), QStringLiteral("3:stuck=0"));
        // The budget is met in whole generations: done of done, at least 24.
        const QStringList evaluations = table->item(0, 1)->text().split(QStringLiteral(" / "));
        QCOMPARE(evaluations.size(), 2);
        QCOMPARE(evaluations[0], evaluations[1]);
        QVERIFY(evaluations[0].toInt() >= 24);
        QCOMPARE(table->item(2, 2)->text(), QString::number(*library.entries[2].gait.fitness, 'f', 3));

        // The map: three columns, per scenario the entry's own fitness and
        // the healthy and robust gaits' under it.
        QVERIFY(panel.showsLibrary());
        const FailureMatrix &map = panel.matrixPlot()->matrix();
        QCOMPARE(map.gaitNames.size(), std::size_t(3));
        QCOMPARE(map.gaitNames[2], QStringLiteral("library gait"));
        QCOMPARE(map.scenarios.size(), std::size_t(4));
        for (std::size_t s = 0; s < 4; ++s) {
            QCOMPARE(map.fitness[0][s], *library.entries[s].healthyFitness);
            QCOMPARE(map.fitness[1][s], *library.entries[s].robustFitness);
            QCOMPARE(map.fitness[2][s], *library.entries[s].gait.fitness);
        }
        // The healthy gait under no failure is the library's healthy entry.
        QCOMPARE(map.fitness[0][0], map.fitness[2][0]);

        // Undo takes the library away, and the map with it.
        doc.undoStack()->undo();
        QVERIFY(!doc.library());
        QVERIFY(!panel.showsLibrary());
        QVERIFY(panel.matrixPlot()->matrix().isEmpty());
        doc.undoStack()->redo();
        QVERIFY(panel.showsLibrary());

        if (const QByteArray dir = qgetenv("LOCO_GRAB_DIR"); !dir.isEmpty()) {
            panel.setRobotDiagnosis(stuckModule3());
            panel.resize(560, 900);
            panel.show();
            QTest::qWait(50);
            QVERIFY(panel.grab().save(QDir(QString::fromLocal8Bit(dir)).filePath(QStringLiteral("failures-library.png"))));
        }
    }

    // A cancelled build keeps what it finished; the next one resumes from
    // it: its finished gaits are kept, not optimised again.
    void aCancelledBuildKeepsItsGaitsAndTheNextResumes()
    {
        StudioDocument doc;
        smallSnake(doc);
        GaitLibraryDialog dialog(&doc);
        dialog.setEvaluationThreads(2);
        dialog.setEvaluationsPerScenario(24);
        QSignalSpy finished(&dialog, &GaitLibraryDialog::buildFinished);
        QSignalSpy stopped(&dialog, &GaitLibraryDialog::buildStopped);
        QVERIFY(dialog.build());
        // Cancel once the healthy gait's row is done.
        QTableWidget *table = dialog.progressTable();
        for (int i = 0; i < 1200 && table->item(1, 1)->text().isEmpty() && finished.isEmpty(); ++i)
            QTest::qWait(20);
        dialog.cancel();
        QVERIFY(waitForEnd(dialog, finished, stopped));
        if (!finished.isEmpty())
            QSKIP("the build finished before the cancel reached it");
        QVERIFY(doc.library());
        const std::size_t kept = doc.library()->entries.size();
        QVERIFY(kept >= 1);
        QVERIFY(!doc.library()->robust);
        const QByteArray healthy = QByteArray::fromStdString(gaitToJson(doc.library()->entries[0].gait));
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("partial")));
        QCOMPARE(dialog.buildButton()->text(), QStringLiteral("Resume"));

        stopped.clear();
        QVERIFY(dialog.build());
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("kept"));
        QVERIFY(waitForEnd(dialog, finished, stopped));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(doc.library()->entries.size(), std::size_t(4));
        QVERIFY(doc.library()->robust);
        QCOMPARE(QByteArray::fromStdString(gaitToJson(doc.library()->entries[0].gait)), healthy);
        QCOMPARE(doc.undoStack()->count(), 2);
    }

    // Rows of modes other than stuck at 0 say their mode, so a library of
    // stuck and limp has distinct rows.
    void libraryRowsNameTheirMode()
    {
        QCOMPARE(FailureMapPlot::scenarioLabel(scenario("2:stuck=0")), QStringLiteral("2"));
        QCOMPARE(FailureMapPlot::scenarioLabel(scenario("2:limp")), QStringLiteral("2 limp"));
        GaitLibrary library;
        library.entries.push_back({scenario("2:limp"), Gait(), std::nullopt, 0.5});
        const FailureMatrix matrix = libraryMatrix(library);
        QVERIFY(std::isnan(matrix.fitness[0][0])); // not scored yet
        QCOMPARE(matrix.fitness[1][0], 0.5);
    }
};

QTEST_MAIN(TestFailureAdaptation)
#include "test_failureadaptation.moc"
