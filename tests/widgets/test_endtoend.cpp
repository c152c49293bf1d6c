// SPDX-License-Identifier: GPL-3.0-or-later
// End to end in a real window (run under xvfb-run): open snake5, optimize
// briefly, see the progress plot fill, mark module 3 stuck, evaluate the
// failure matrix, save the project, reopen it and find everything back.
#include "failures/failurepanel.h"
#include "fitness/evaluation.h"
#include "languageswitcher.h"
#include "mainwindow.h"
#include "optim/optimizationrequest.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "document/studiodocument.h"
#include "view3d/simview.h"

#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "plot/qcustomplotheader.h"

using namespace loco;

class TestEndToEnd : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void designOptimizeFailSaveReopen()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
        LanguageSwitcher languages;
        const QString project = dir.filePath(QStringLiteral("e2e.locoproj"));
        {
            MainWindow window(settings, languages);
            window.setRecoveryPath(dir.filePath(QStringLiteral("recovery.locoproj")));
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            QVERIFY(window.openFile(QStringLiteral(LOCO_SOURCE_DIR "/robots/snake5.grid")));
            QTRY_VERIFY_WITH_TIMEOUT(window.simView()->simulatedTime() > 0.2, 15000);

            OptimizationRequest run = window.optimizerPanel()->settings();
            run.method = "pso";
            run.iterations = 3;
            run.seconds = 2;
            run.threads = 2;
            window.optimizerPanel()->setSettings(run);
            QSignalSpy finished(window.optimizerPanel(), &OptimizerPanel::runFinished);
            QVERIFY(window.optimizerPanel()->start());
            QVERIFY(finished.wait(120000));
            QCOMPARE(window.progressPlot()->runCount(), 1);
            QVERIFY(window.progressPlot()->bestGraph(1) && window.progressPlot()->bestGraph(1)->data()->size() >= 3);
            QCOMPARE(window.document()->gaits().size(), std::size_t(1));
            QCOMPARE(window.document()->runs().size(), std::size_t(1));

            window.failurePanel()->cycleFailure(3);
            QCOMPARE(window.document()->failures().failure(3).health, ModuleHealth::Stuck);
            window.failurePanel()->setEvaluationSeconds(2);
            QSignalSpy matrixDone(window.failurePanel(), &FailurePanel::evaluationFinished);
            QVERIFY(window.failurePanel()->evaluateCombinations());
            QVERIFY(matrixDone.wait(120000));
            QCOMPARE(window.failurePanel()->matrix().scenarios.size(), std::size_t(6));

            if (const QByteArray shots = qgetenv("LOCO_SCREENSHOT_DIR"); !shots.isEmpty())
                window.grab().save(QString::fromLocal8Bit(shots) + QStringLiteral("/studio.png"));

            QVERIFY(window.isWindowModified());
            QVERIFY(window.saveProjectAs(project));
            QVERIFY(!window.isWindowModified());
        }
        MainWindow reopened(settings, languages);
        reopened.show();
        QVERIFY(reopened.openFile(project));
        QCOMPARE(reopened.document()->organism()->name(), std::string("snake5"));
        QCOMPARE(reopened.document()->failures().toString(), std::string("3:stuck=0"));
        QCOMPARE(reopened.document()->gaits().size(), std::size_t(1));
        QVERIFY(reopened.document()->gaitFits(0));
        QCOMPARE(reopened.document()->runs().size(), std::size_t(1));
        QCOMPARE(reopened.progressPlot()->runCount(), 1);
        QCOMPARE(reopened.optimizerPanel()->settings().iterations, 3);
        QVERIFY(!reopened.isWindowModified());
    }

    // A new user's journey on a branched shape: open the cross, press Start
    // with the Optimizer's defaults (only a shorter budget), and watch the
    // best gait walk forward in the view.
    void crossWalksForwardWithTheDefaultMethod()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
        LanguageSwitcher languages;
        MainWindow window(settings, languages);
        window.setRecoveryPath(dir.filePath(QStringLiteral("recovery.locoproj")));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFile(QStringLiteral(LOCO_SOURCE_DIR "/robots/cross.grid")));

        OptimizationRequest run = window.optimizerPanel()->settings();
        QCOMPARE(run.method, std::string(kDefaultMethod));
        QCOMPARE(run.structuredStarts, kDefaultStructuredStarts);
        run.iterations = 0;
        run.evaluations = 300;
        run.threads = 2;
        window.optimizerPanel()->setSettings(run);
        QSignalSpy finished(window.optimizerPanel(), &OptimizerPanel::runFinished);
        QVERIFY(window.optimizerPanel()->start());
        QVERIFY(finished.wait(300000));
        QCOMPARE(window.document()->gaits().size(), std::size_t(1));
        const Gait &best = window.document()->gaits().front().gait;

        // It moves the cross forward, by the simulator the studio uses ...
        const Simulator simulator(*window.document()->organism(), best.config);
        const Evaluation walked = evaluate(simulator, best.kind, best.parameters, {best.task, best.weights, best.duration});
        QVERIFY2(walked.motion.dx > 0.05, qPrintable(QString::number(walked.motion.dx)));
        QVERIFY2(std::abs(walked.motion.dheading) < 0.2, qPrintable(QString::number(walked.motion.dheading)));
        // ... and the view plays it.
        QCOMPARE(window.document()->currentGait(), 0);
        QTRY_VERIFY_WITH_TIMEOUT(window.simView()->scene() && window.simView()->scene()->parameters == best.parameters, 10000);
        // New frames of a moving simulation (the 10 s loop may restart meanwhile).
        const std::uint64_t frames = window.simView()->framesShown();
        const double from = window.simView()->simulatedTime();
        QTRY_VERIFY_WITH_TIMEOUT(window.simView()->framesShown() > frames + 10, 15000);
        QVERIFY(window.simView()->simulatedTime() != from);
    }
};

QTEST_MAIN(TestEndToEnd)
#include "test_endtoend.moc"
