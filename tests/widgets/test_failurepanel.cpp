// SPDX-License-Identifier: GPL-3.0-or-later
// Failure panel: marking modules, the failure matrix job and plot, and the
// request to train for the current failures. Set LOCO_GRAB_DIR to also
// write a PNG of a bigger failure matrix there.
#include "failures/failurematrixjob.h"
#include "failures/failuremapplot.h"
#include "failures/failurepanel.h"
#include "document/wavegait.h"
#include "document/studiodocument.h"

#include "cpg/travellingwave.h"
#include "fitness/evaluation.h"
#include "organism/gridfile.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <numbers>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

QPushButton *buttonWithText(QWidget &parent, const QString &text)
{
    for (QPushButton *b : parent.findChildren<QPushButton *>())
        if (b->text() == text)
            return b;
    return nullptr;
}

FailureMatrixJob::Input waveInput(const Organism &organism, int k, double seconds)
{
    return {organism, {QStringLiteral("wave")}, {travellingWaveGait(organism)}, k, seconds, 0};
}

} // namespace

class TestFailurePanel : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void cycleFailureCyclesTheStates()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        QSignalSpy changed(&doc, &StudioDocument::failuresChanged);

        panel.cycleFailure(2);
        QCOMPARE(doc.failures().failure(2), (ModuleFailure{ModuleHealth::Stuck, 0.0}));
        QCOMPARE(panel.stateEditor(2)->currentIndex(), 1);
        QVERIFY(panel.valueEditor(2)->isEnabled());
        panel.cycleFailure(2);
        QCOMPARE(doc.failures().failure(2).health, ModuleHealth::Limp);
        QVERIFY(!panel.valueEditor(2)->isEnabled());
        panel.cycleFailure(2);
        QCOMPARE(doc.failures().failure(2), (ModuleFailure{ModuleHealth::Weak, 0.5}));
        QCOMPARE(panel.valueEditor(2)->value(), 0.5);
        panel.cycleFailure(2);
        QVERIFY(doc.failures().isHealthy());
        QCOMPARE(panel.stateEditor(2)->currentIndex(), 0);
        QCOMPARE(changed.count(), 4);

        // Other modules are untouched; an unknown id does nothing.
        panel.cycleFailure(4);
        panel.cycleFailure(9);
        QCOMPARE(doc.failures().toString(), std::string("4:stuck=0"));
        // A change made elsewhere (the 3D view, an undo) shows in the table.
        doc.setFailures(*FailureScenario::parse("1:limp,5:weak=0.25", 5));
        QCOMPARE(panel.stateEditor(1)->currentIndex(), 2);
        QCOMPARE(panel.stateEditor(4)->currentIndex(), 0);
        QCOMPARE(panel.valueEditor(5)->value(), 0.25);
        // Reset all.
        QPushButton *reset = buttonWithText(panel, QStringLiteral("Reset all"));
        QVERIFY(reset);
        reset->click();
        QVERIFY(doc.failures().isHealthy());
    }

    void failureEditsAreUndoable()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        QUndoStack *stack = doc.undoStack();
        panel.cycleFailure(2);
        QCOMPARE(doc.failures().toString(), std::string("2:stuck=0"));
        QCOMPARE(stack->count(), 1);
        QCOMPARE(stack->undoText(), QStringLiteral("Mark module 2 stuck"));
        QVERIFY(!stack->isClean());
        // Turning the angle is one step, however many values it passes.
        for (const double angle : {0.1, 0.2, 0.3})
            panel.valueEditor(2)->setValue(angle);
        QCOMPARE(stack->count(), 2);
        QCOMPARE(doc.failures().failure(2).value, 0.3);
        stack->undo();
        QCOMPARE(doc.failures().failure(2).value, 0.0);
        stack->undo();
        QVERIFY(doc.failures().isHealthy());
        QVERIFY(stack->isClean());
        stack->redo();
        QCOMPARE(doc.failures().toString(), std::string("2:stuck=0"));
        // Reset all is one step too.
        panel.cycleFailure(4);
        panel.resetAll();
        QVERIFY(doc.failures().isHealthy());
        stack->undo();
        QCOMPARE(doc.failures().toString(), std::string("2:stuck=0,4:stuck=0"));
    }

    void tableEditsSetAngleAndFraction()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        QCOMPARE(panel.stateEditor(5) != nullptr, true);
        QVERIFY(!panel.stateEditor(6));

        panel.stateEditor(3)->setCurrentIndex(1); // stuck
        QCOMPARE(doc.failures().failure(3), (ModuleFailure{ModuleHealth::Stuck, 0.0}));
        QDoubleSpinBox *spin = panel.valueEditor(3);
        QVERIFY(spin->isEnabled());
        QVERIFY(spin->maximum() <= std::numbers::pi / 2 + 1e-3 && spin->minimum() >= -std::numbers::pi / 2 - 1e-3);
        spin->setValue(0.4);
        QCOMPARE(doc.failures().failure(3).value, 0.4);
        spin->setValue(-0.75);
        QCOMPARE(doc.failures().failure(3).value, -0.75);
        // The spin box's rounded limit never puts the hinge past its stop.
        spin->setValue(spin->maximum());
        QVERIFY(doc.failures().failure(3).value <= std::numbers::pi / 2);

        panel.stateEditor(3)->setCurrentIndex(3); // weak
        QCOMPARE(doc.failures().failure(3), (ModuleFailure{ModuleHealth::Weak, 0.5}));
        QCOMPARE(spin->minimum(), 0.0);
        QCOMPARE(spin->maximum(), 1.0);
        spin->setValue(0.3);
        QCOMPARE(doc.failures().failure(3).value, 0.3);

        panel.stateEditor(3)->setCurrentIndex(2); // limp: no value
        QCOMPARE(doc.failures().failure(3), (ModuleFailure{ModuleHealth::Limp, 0.0}));
        QVERIFY(!spin->isEnabled());
        panel.stateEditor(3)->setCurrentIndex(0);
        QVERIFY(doc.failures().isHealthy());
        QVERIFY(!panel.valueEditor(3)->isEnabled());

        // A new organism gives one row per module.
        doc.setOrganism(robot("snake3"));
        QVERIFY(panel.stateEditor(3));
        QVERIFY(!panel.stateEditor(4));
    }

    void matrixJobScoresEveryScenario()
    {
        const Organism snake5 = robot("snake5");
        FailureMatrixJob job(waveInput(snake5, 1, 2.0));
        QSignalSpy finished(&job, &FailureMatrixJob::finished);
        QSignalSpy progress(&job, &FailureMatrixJob::progress);
        QVERIFY(job.start());
        QVERIFY(!job.start()); // once
        QVERIFY(job.isRunning());
        QVERIFY(finished.wait(120000));
        QVERIFY(!job.isRunning());

        const FailureMatrix &m = job.result();
        QCOMPARE(m.scenarios.size(), std::size_t(6));
        QVERIFY(m.scenarios.front().isHealthy());
        for (int i = 1; i <= 5; ++i) {
            QCOMPARE(FailureMatrix::failedCount(m.scenarios[std::size_t(i)]), 1);
            QCOMPARE(m.scenarios[std::size_t(i)].failure(i), (ModuleFailure{ModuleHealth::Stuck, 0.0}));
        }
        QCOMPARE(m.fitness.size(), std::size_t(1));
        QCOMPARE(m.fitness[0].size(), std::size_t(6));
        QCOMPARE(m.seconds, 2.0);
        QVERIFY(!progress.isEmpty());
        QCOMPARE(progress.last().at(0).toInt(), 6);
        QCOMPARE(progress.last().at(1).toInt(), 6);

        // The same numbers as a plain evaluation: nothing lost on the way.
        const Gait wave = travellingWaveGait(snake5);
        for (std::size_t s = 0; s < m.scenarios.size(); ++s) {
            const Simulator simulator(snake5, wave.config, m.scenarios[s]);
            const double expected =
                evaluate(simulator, wave.kind, wave.parameters, {wave.task, wave.weights, 2.0}).fitness;
            QCOMPARE(m.fitness[0][s], expected);
        }
        // The healthy wave moves forward; a stuck module does not help it.
        QVERIFY(m.fitness[0][0] > 0);
    }

    void matrixJobRefusesGaitOfAnotherShape()
    {
        FailureMatrixJob::Input input = waveInput(robot("snake5"), 1, 1.0);
        input.gaits.push_back(travellingWaveGait(robot("snake4")));
        input.gaitNames.push_back(QStringLiteral("snake4 wave"));
        FailureMatrixJob job(std::move(input));
        QSignalSpy failed(&job, &FailureMatrixJob::failed);
        QVERIFY(!job.start());
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.first().at(0).toString().contains(QStringLiteral("snake4 wave")));
    }

    void cancelAndDestroyMidRunAreCleanAndBounded()
    {
        const Organism snake5 = robot("snake5");
        {
            // K = 3 for 60 s: 26 scenarios, seconds of work.
            FailureMatrixJob job(waveInput(snake5, 3, 60.0));
            QSignalSpy cancelled(&job, &FailureMatrixJob::cancelled);
            QSignalSpy finished(&job, &FailureMatrixJob::finished);
            QVERIFY(job.start());
            QTest::qWait(50);
            QElapsedTimer timer;
            timer.start();
            job.cancel();
            QVERIFY(cancelled.wait(20000));
            QVERIFY2(timer.elapsed() < 10000, "cancelling took too long");
            QCOMPARE(finished.count(), 0);
            QVERIFY(job.result().isEmpty());
            QVERIFY(!job.isRunning());
        }
        {
            QElapsedTimer timer;
            timer.start();
            {
                auto job = std::make_unique<FailureMatrixJob>(waveInput(snake5, 3, 60.0));
                QVERIFY(job->start());
                QTest::qWait(20);
                QVERIFY(job->isRunning());
            } // destroyed while running: cancels and joins
            QVERIFY2(timer.elapsed() < 10000, "destroying a running job took too long");
        }
        {
            // A panel closed mid-run takes its job down with it.
            StudioDocument doc;
            doc.setOrganism(snake5);
            QElapsedTimer timer;
            timer.start();
            {
                FailurePanel panel(&doc);
                panel.setMaxFailed(3);
                panel.setEvaluationSeconds(60);
                QVERIFY(panel.evaluateCombinations());
                QVERIFY(panel.isEvaluating());
                QTest::qWait(20);
            }
            QVERIFY2(timer.elapsed() < 10000, "destroying a running panel took too long");
        }
    }

    void newShapeDropsARunningEvaluation()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        panel.setEvaluationSeconds(2);
        QSignalSpy done(&panel, &FailurePanel::evaluationFinished);
        QVERIFY(panel.evaluateCombinations());
        doc.setOrganism(robot("snake4"));
        QVERIFY(!panel.isEvaluating()); // at once, without waiting for the old job
        QTest::qWait(300);
        QCOMPARE(done.count(), 0);    // its stale result never arrives
        QVERIFY(panel.matrix().isEmpty());
        QVERIFY(panel.evaluateCombinations());
        QVERIFY(done.wait(60000));
        QCOMPARE(panel.matrix().scenarios.size(), std::size_t(5)); // snake4: healthy + 4
    }

    void failureMapLabelsCellsAndPlaysAClickedScenario()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        panel.resize(700, 900);
        panel.setMaxFailed(1);
        panel.setEvaluationSeconds(2);
        QSignalSpy done(&panel, &FailurePanel::evaluationFinished);
        QVERIFY(panel.evaluateCombinations());
        QVERIFY(!panel.evaluateCombinations()); // one at a time
        QVERIFY(done.wait(120000));
        QVERIFY(!panel.isEvaluating());

        const FailureMatrix &m = panel.matrix();
        QCOMPARE(m.gaitNames, std::vector<QString>{QStringLiteral("travelling wave")});
        QCOMPARE(m.scenarios.size(), std::size_t(6));
        QVERIFY(m.scenarios.front().isHealthy());

        FailureMapPlot *map = panel.matrixPlot();
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        map->replot();
        // Columns named by gait, rows by the failed modules, healthy on top.
        auto columns = qSharedPointerCast<QCPAxisTickerText>(map->xAxis2->ticker());
        QCOMPARE(columns->ticks().value(0.0), QStringLiteral("travelling wave"));
        auto rows = qSharedPointerCast<QCPAxisTickerText>(map->yAxis->ticker());
        QCOMPARE(rows->ticks().value(0.0), QStringLiteral("healthy"));
        QCOMPARE(rows->ticks().value(3.0), QStringLiteral("3"));
        QVERIFY(map->cellCentre(0, 0).y() < map->cellCentre(0, 5).y());
        QVERIFY(map->showsCellValues()); // six rows at this size: every fitness is written

        // The worst case is the lowest fitness of the column.
        const auto lowest = std::min_element(m.fitness[0].begin(), m.fitness[0].end()) - m.fitness[0].begin();
        QCOMPARE(map->worstScenarios(), std::vector<int>{static_cast<int>(lowest)});

        // A cell's tooltip names its gait, failed module and fitness.
        int gait = -1, scenario = -1;
        QVERIFY(map->cellAt(map->cellCentre(0, 3), gait, scenario));
        QCOMPARE(gait, 0);
        QCOMPARE(scenario, 3);
        const QString tip = map->cellToolTip(0, 3);
        QVERIFY2(tip.contains(QStringLiteral("module 3 stuck at 0 rad")), qPrintable(tip));
        QVERIFY2(tip.contains(QStringLiteral("travelling wave")), qPrintable(tip));
        QVERIFY2(tip.contains(QString::number(m.fitness[0][3], 'f', 4)), qPrintable(tip));
        QVERIFY(!map->cellAt(QPoint(1, 1), gait, scenario)); // outside the cells

        // A click plays that scenario: the document's failures become it.
        QVERIFY(doc.failures().isHealthy());
        QTest::mouseClick(map, Qt::LeftButton, {}, map->cellCentre(0, 3));
        QCOMPARE(doc.failures(), m.scenarios[3]);
        QCOMPARE(doc.failures().failure(3).health, ModuleHealth::Stuck);
        QTest::mouseClick(map, Qt::LeftButton, {}, map->cellCentre(0, 0));
        QVERIFY(doc.failures().isHealthy());

        // CSV: one row per scenario in the --fail text form, then fitness.
        QTemporaryDir dir;
        QVERIFY(panel.exportMatrixTo(dir.filePath(QStringLiteral("map.csv"))).isEmpty());
        QFile csv(dir.filePath(QStringLiteral("map.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(csv.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 7);
        QCOMPARE(lines[0], QStringLiteral("scenario,failed,\"travelling wave\""));
        QCOMPARE(lines[1], QStringLiteral("\"none\",0,") + QString::number(m.fitness[0][0], 'g', 10));
        QVERIFY(lines[4].startsWith(QStringLiteral("\"3:stuck=0\",1,")));
        for (const char *suffix : {"png", "svg"}) {
            const QString path = dir.filePath(QStringLiteral("map.") + QLatin1String(suffix));
            QVERIFY(panel.exportMatrixTo(path).isEmpty());
            QVERIFY(QFileInfo(path).size() > 1000);
        }
        QVERIFY(!panel.exportMatrixTo(dir.filePath(QStringLiteral("map.txt"))).isEmpty());
    }

    void failureMapHidesNumbersWhenCellsAreTooSmall()
    {
        FailureMatrix m;
        m.gaitNames = {QStringLiteral("a")};
        for (int s = 0; s < 200; ++s) {
            FailureScenario scenario;
            if (s > 0)
                scenario.set(s, {ModuleHealth::Stuck, 0});
            m.scenarios.push_back(scenario);
        }
        m.fitness = {std::vector<double>(200, 0.5)};
        m.fitness[0][17] = 0.1;
        FailureMapPlot map;
        map.resize(500, 400);
        map.setMatrix(m);
        map.show();
        QVERIFY(QTest::qWaitForWindowExposed(&map));
        map.replot();
        QVERIFY(!map.showsCellValues());
        QCOMPARE(map.worstScenarios(), std::vector<int>{17});
        // Not every row is labelled, but labelled rows keep their names.
        auto rows = qSharedPointerCast<QCPAxisTickerText>(map.yAxis->ticker());
        QVERIFY(rows->ticks().size() <= 30);
        QCOMPARE(rows->ticks().value(0.0), QStringLiteral("healthy"));
        QVERIFY(map.cellToolTip(0, 17).contains(QStringLiteral("module 17 stuck")));
        QVERIFY(map.cellToolTip(0, 17).contains(QStringLiteral("worst")));
    }

    void panelEvaluatesAllFittingGaits()
    {
        StudioDocument doc;
        const Organism snake5 = robot("snake5");
        doc.setOrganism(snake5);
        Gait slow = gaitFor(snake5, CpgKind::Sine, travellingWave(5, -3, 0.5, 0.1));
        doc.addGait({QStringLiteral("slow"), slow});
        doc.addGait({QStringLiteral("snake4"), travellingWaveGait(robot("snake4"))});
        doc.addGait({QStringLiteral("wave"), travellingWaveGait(snake5)});
        doc.setCurrentGait(2);
        FailurePanel panel(&doc);
        panel.setEvaluationSeconds(1);
        QSignalSpy done(&panel, &FailurePanel::evaluationFinished);

        // Only the current gait.
        QVERIFY(panel.evaluateCombinations());
        QVERIFY(done.wait(120000));
        QCOMPARE(panel.matrix().gaitNames, std::vector<QString>{QStringLiteral("wave")});

        // Every gait made for this shape; the snake4 gait is left out.
        panel.setIncludeAllFittingGaits(true);
        QVERIFY(panel.evaluateCombinations());
        QVERIFY(done.wait(120000));
        QCOMPARE(panel.matrix().gaitNames, (std::vector<QString>{QStringLiteral("slow"), QStringLiteral("wave")}));
        QCOMPARE(panel.matrix().fitness.size(), std::size_t(2));
        QCOMPARE(panel.matrixPlot()->worstScenarios().size(), std::size_t(2));
        auto ticker = qSharedPointerCast<QCPAxisTickerText>(panel.matrixPlot()->xAxis2->ticker());
        QCOMPARE(ticker->ticks().value(1.0), QStringLiteral("wave"));

        // A new shape clears the stale matrix.
        doc.setOrganism(robot("snake3"));
        QVERIFY(panel.matrix().isEmpty());
        QVERIFY(panel.matrixPlot()->worstScenarios().empty());
    }

    void trainButtonEmitsHealthyAndCurrentScenario()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        FailurePanel panel(&doc);
        std::vector<std::vector<FailureScenario>> requests;
        connect(&panel, &FailurePanel::trainForScenariosRequested, this,
                [&](const std::vector<FailureScenario> &s) { requests.push_back(s); });
        QPushButton *train = buttonWithText(panel, QStringLiteral("Train for these failures"));
        QVERIFY(train);
        QVERIFY(!train->isEnabled()); // nothing to train for on a healthy robot
        const FailureScenario current = *FailureScenario::parse("2:stuck=0.3,4:limp", 5);
        doc.setFailures(current);
        QVERIFY(train->isEnabled());
        train->click();
        QCOMPARE(requests.size(), std::size_t(1));
        QCOMPARE(requests[0].size(), std::size_t(2));
        QVERIFY(requests[0][0].isHealthy());
        QVERIFY(requests[0][1] == current);
    }

    void grabFailureMatrix()
    {
        const QByteArray dir = qgetenv("LOCO_GRAB_DIR");
        if (dir.isEmpty())
            QSKIP("set LOCO_GRAB_DIR to write a picture");
        StudioDocument doc;
        const Organism snake5 = robot("snake5");
        doc.setOrganism(snake5);
        doc.addGait({QStringLiteral("wave c=-3"), travellingWaveGait(snake5)});
        doc.addGait({QStringLiteral("wave c=-2"), gaitFor(snake5, CpgKind::Sine, travellingWave(5, -2, 0.6, 0.2))});
        doc.addGait({QStringLiteral("slow wave"), gaitFor(snake5, CpgKind::Sine, travellingWave(5, -3, 0.5, 0.1))});
        doc.setCurrentGait(0);
        FailurePanel panel(&doc);
        panel.resize(640, 900);
        panel.setIncludeAllFittingGaits(true);
        panel.setMaxFailed(2);
        panel.setEvaluationSeconds(10);
        QSignalSpy done(&panel, &FailurePanel::evaluationFinished);
        QVERIFY(panel.evaluateCombinations());
        QVERIFY(done.wait(240000));
        // The numbers behind the picture.
        QVERIFY(panel.exportMatrixTo(QString::fromLocal8Bit(dir) + QStringLiteral("/failuremap.csv")).isEmpty());
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QVERIFY(panel.matrixPlot()->savePng(QString::fromLocal8Bit(dir) + QStringLiteral("/failuremap.png"), 640, 420));
        QVERIFY(panel.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/failurepanel.png")));
    }
};

QTEST_MAIN(TestFailurePanel)
#include "test_failurepanel.moc"
