// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 24, items 8 and 9 in the Optimizer dock: a stopped run continues
// without a checkpoint file chosen beforehand and ends exactly as an
// uninterrupted run; stopping and continuing leaves one gait per run, not
// one per stop; the run buttons keep their place whatever the status says.
#include "optim/bestgait.h"
#include "optim/evaluator.h"
#include "optimizer/optimizationjob.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "optimizer/statusline.h"
#include "organism/gridfile.h"
#include "document/studiodocument.h"
#include "plot/qcustomplotheader.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

#include <algorithm>
#include <set>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    const GridParseResult r = loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid");
    if (!r.ok())
        qFatal("cannot load %s", name);
    return r.organism;
}

OptimizationRequest shortPso(int iterations)
{
    OptimizationRequest s;
    s.method = "pso";
    s.kind = CpgKind::Sine;
    s.seconds = 0.5;
    s.iterations = iterations;
    s.threads = 2;
    return s;
}

// The run nobody stopped: what a continued one must end with.
struct Uninterrupted
{
    std::vector<ProgressRecord> history;
    Gait best;
};

Uninterrupted uninterrupted(const Organism &organism, const OptimizationRequest &request)
{
    const auto problem = request.problem(organism);
    if (!problem)
        qFatal("bad request");
    OptimizationRun run(*problem, request.method, request.seed, request.methodOptions());
    Evaluator evaluator(request.threads);
    run.run(evaluator, request.budget(), {});
    return {run.history(), bestGait(run)};
}

QPushButton *button(QWidget &panel, const char *name)
{
    auto *b = panel.findChild<QPushButton *>(QLatin1String(name));
    if (!b)
        qFatal("no button %s", name);
    return b;
}

// Clicks `name` once the `records`-th progress record of a run has arrived.
class ClickAfter final : public QObject
{
public:
    ClickAfter(OptimizerPanel &panel, const char *name, std::size_t records) : m_records(records)
    {
        QPushButton *target = button(panel, name);
        connect(&panel, &OptimizerPanel::jobStarted, this, [this, target](OptimizationJob *job) {
            m_seen = 0;
            connect(job, &OptimizationJob::progress, this, [this, target] {
                if (++m_seen == m_records && m_armed) {
                    m_armed = false;
                    QTest::mouseClick(target, Qt::LeftButton);
                }
            });
        });
    }
    void arm() { m_armed = true; }

private:
    std::size_t m_records;
    std::size_t m_seen = 0;
    bool m_armed = true;
};

} // namespace

class TestOptimizerContinue : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    // Stop, then Continue with no checkpoint file anywhere: the result is
    // the uninterrupted run's, bit for bit, and the project holds one gait
    // and one record of it.
    void aStoppedRunContinuesAsIfNeverStopped()
    {
        const OptimizationRequest request = shortPso(6);
        const Uninterrupted whole = uninterrupted(robot("snake3"), request);

        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        OptimizerPanel panel;
        ProgressPlot plot;
        panel.setDocument(&doc);
        panel.setProgressPlot(&plot);
        panel.setSettings(request);
        QVERIFY(panel.checkpointPath().isEmpty());
        QPushButton *continueRun = button(panel, "continueButton");
        QVERIFY(!continueRun->isEnabled()); // nothing stopped yet

        ClickAfter stopAfterTwo(panel, "stopButton", 2);
        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(0).toBool(), false);
        const int stoppedAt = panel.job()->history().back().iteration;
        QVERIFY(stoppedAt >= 2 && stoppedAt < 6);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(doc.gaits().front().name, QStringLiteral("pso sine #1"));
        QCOMPARE(*doc.gaits().front().gait.fitness, whole.history[std::size_t(stoppedAt - 1)].bestFitness);
        QVERIFY2(panel.statusText().contains(QLatin1String("Continue")), qPrintable(panel.statusText()));
        QVERIFY(continueRun->isEnabled());
        QVERIFY2(continueRun->toolTip().contains(QStringLiteral("iteration %1").arg(stoppedAt)),
                 qPrintable(continueRun->toolTip()));

        QTest::mouseClick(continueRun, Qt::LeftButton);
        QVERIFY(!continueRun->isEnabled());
        QVERIFY2(panel.statusText().contains(QStringLiteral("Continuing pso sine #1 from iteration %1").arg(stoppedAt)),
                 qPrintable(panel.statusText()));
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(0).toBool(), true);
        QCOMPARE(finished.last().at(1).toInt(), 0); // the same gait, in its place

        // One gait, one record: the uninterrupted run's.
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        const Gait &gait = doc.gaits().front().gait;
        QCOMPARE(doc.gaits().front().name, QStringLiteral("pso sine #1"));
        QCOMPARE(gait.parameters, whole.best.parameters);
        QCOMPARE(*gait.fitness, *whole.best.fitness);
        QCOMPARE(doc.runs().size(), std::size_t(1));
        const std::vector<ProgressRecord> &history = doc.runs().front().history;
        QCOMPARE(history.size(), whole.history.size());
        for (std::size_t i = 0; i < history.size(); ++i) {
            QCOMPARE(history[i].iteration, whole.history[i].iteration);
            QCOMPARE(history[i].trueEvaluations, whole.history[i].trueEvaluations);
            QCOMPARE(history[i].bestFitness, whole.history[i].bestFitness);
            QCOMPARE(history[i].meanFitness, whole.history[i].meanFitness);
        }
        // The plot went on drawing the same run.
        QCOMPARE(plot.runCount(), 1);
        QCOMPARE(plot.bestGraph(plot.runIds().front())->dataCount(), 6);
        QVERIFY(!continueRun->isEnabled()); // it ended: nothing left to continue

        // Undo takes back the continuation: the gait the stop added is back.
        QVERIFY2(doc.undoStack()->undoText().contains(QLatin1String("pso sine #1")), qPrintable(doc.undoStack()->undoText()));
        doc.undoStack()->undo();
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(*doc.gaits().front().gait.fitness, whole.history[std::size_t(stoppedAt - 1)].bestFitness);
        QCOMPARE(doc.runs().front().history.size(), std::size_t(stoppedAt));
        doc.undoStack()->undo();
        QVERIFY(doc.gaits().empty());
    }

    // Stopped twice and continued twice: still one gait, the uninterrupted run's.
    void stoppingAgainStillLeavesOneGait()
    {
        const OptimizationRequest request = shortPso(6);
        const Uninterrupted whole = uninterrupted(robot("snake3"), request);
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        OptimizerPanel panel;
        panel.setDocument(&doc);
        panel.setSettings(request);
        ClickAfter stop(panel, "stopButton", 1);
        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        stop.arm();
        QTest::mouseClick(button(panel, "continueButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(0).toBool(), false);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QVERIFY(button(panel, "continueButton")->isEnabled());
        QTest::mouseClick(button(panel, "continueButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(0).toBool(), true);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(doc.runs().size(), std::size_t(1));
        QCOMPARE(doc.gaits().front().gait.parameters, whole.best.parameters);
        QCOMPARE(doc.runs().front().history.back().bestFitness, whole.history.back().bestFitness);
    }

    // Continue is for the last stopped run of this robot: another robot, a
    // new Start or another project turn it off, and its tooltip says why.
    void continueIsForTheLastStoppedRunOfThisRobot()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        OptimizerPanel panel;
        panel.setDocument(&doc);
        panel.setSettings(shortPso(100));
        ClickAfter stop(panel, "stopButton", 1);
        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QPushButton *continueRun = button(panel, "continueButton");
        QVERIFY(continueRun->isEnabled());

        doc.setOrganism(robot("snake5")); // the robot edited since
        QVERIFY(!continueRun->isEnabled());
        QVERIFY2(continueRun->toolTip().contains(QLatin1String("robot has changed")), qPrintable(continueRun->toolTip()));
        QVERIFY(!panel.continueStopped());
        doc.setOrganism(robot("snake3"));
        QVERIFY(continueRun->isEnabled());

        stop.arm();
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton); // a new run
        QVERIFY(!continueRun->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(doc.gaits().size(), std::size_t(2)); // "pso sine #1" and "#2"
        QVERIFY(continueRun->isEnabled()); // now #2 can be continued

        doc.replace({}); // another project
        QVERIFY(!continueRun->isEnabled());
        QVERIFY2(continueRun->toolTip().contains(QLatin1String("Nothing to continue")), qPrintable(continueRun->toolTip()));
    }

    // Repeats: a series stopped in its first repeat continues with that
    // repeat and the next, and adds the best of them once.
    void aStoppedSeriesContinuesItsRepeats()
    {
        const OptimizationRequest request = shortPso(3);
        OptimizationRequest second = request;
        second.seed = 2;
        const Uninterrupted one = uninterrupted(robot("snake3"), request);
        const Uninterrupted two = uninterrupted(robot("snake3"), second);
        const Uninterrupted &best = *one.best.fitness >= *two.best.fitness ? one : two;

        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        OptimizerPanel panel;
        ProgressPlot plot;
        panel.setDocument(&doc);
        panel.setProgressPlot(&plot);
        panel.setSettings(request);
        panel.findChild<QSpinBox *>(QStringLiteral("repeatsSpin"))->setValue(2);
        ClickAfter stop(panel, "stopButton", 1);
        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.last().at(0).toBool(), false);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QTest::mouseClick(button(panel, "continueButton"), Qt::LeftButton);
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.last().at(0).toBool(), true);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(doc.gaits().front().gait.parameters, best.best.parameters);
        QCOMPARE(*doc.gaits().front().gait.fitness, *best.best.fitness);
        QCOMPARE(plot.runCount(), 2); // the continued repeat went on in its own series
        for (const int id : plot.runIds())
            QCOMPARE(plot.bestGraph(id)->dataCount(), 3);
    }

    // Item 8: the Start/Pause/Stop row jumped 14 px each iteration as the
    // status under the progress bar wrapped, and two Stop clicks landed on
    // nothing. Whatever the status says, the buttons stay where they are,
    // and the whole status can still be read (its tooltip).
    void theRunButtonsKeepTheirPlace()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        QWidget host;
        auto *layout = new QHBoxLayout(&host);
        auto *panel = new OptimizerPanel(&host);
        layout->addWidget(panel);
        panel->setDocument(&doc);
        panel->setSettings(shortPso(5));
        host.resize(340, 720);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));

        QPushButton *stopButton = button(*panel, "stopButton");
        QPushButton *startButton = button(*panel, "startButton");
        auto *status = panel->findChild<StatusLine *>(QStringLiteral("statusLabel"));
        QVERIFY(status);
        std::set<std::pair<int, int>> stopPlaces, startPlaces;
        std::set<QString> messages;
        const auto look = [&] {
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest); // as the next paint would
            const QPoint stop = stopButton->mapTo(&host, QPoint(0, 0));
            const QPoint start = startButton->mapTo(&host, QPoint(0, 0));
            stopPlaces.insert({stop.x(), stop.y()});
            startPlaces.insert({start.x(), start.y()});
            messages.insert(panel->statusText());
            QCOMPARE(status->toolTip(), panel->statusText()); // the whole message, however it is cut
        };
        look();
        QObject context;
        int records = 0;
        connect(panel, &OptimizerPanel::jobStarted, &context, [&](OptimizationJob *job) {
            connect(job, &OptimizationJob::stateChanged, &context, look);
            connect(job, &OptimizationJob::progress, &context, [&] {
                look();
                if (++records == 1)
                    QTest::mouseClick(button(*panel, "pauseButton"), Qt::LeftButton);
                if (records == 3)
                    QTest::mouseClick(stopButton, Qt::LeftButton);
            });
            connect(job, &OptimizationJob::paused, &context, [&] {
                look();
                QTest::mouseClick(button(*panel, "resumeButton"), Qt::LeftButton);
            });
        });
        QSignalSpy finished(panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(startButton, Qt::LeftButton);
        look();
        QVERIFY(finished.wait(60000));
        look();
        // An error of many lines, too.
        const QString folder = QStringLiteral("/a-folder-that-is-not-there").repeated(8);
        panel->startFromCheckpoint(folder + QStringLiteral("/run.ckpt"));
        look();
        if (const QByteArray shots = qgetenv("LOCO_SCREENSHOT_DIR"); !shots.isEmpty())
            host.grab().save(QString::fromLocal8Bit(shots) + QStringLiteral("/optimizer-run-controls.png"));
        qInfo("%zu status messages, stop button at %zu place(s)", messages.size(), stopPlaces.size());
        QVERIFY(messages.size() >= 5); // running, best…, pausing, paused, stopping, stopped, the error
        QCOMPARE(stopPlaces.size(), std::size_t(1));
        QCOMPARE(startPlaces.size(), std::size_t(1));
        QVERIFY(status->isElided()); // the error did not fit its lines…
        QVERIFY(panel->statusText().contains(QLatin1String("run.ckpt"))); // …and is whole in the tooltip
    }
};

QTEST_MAIN(TestOptimizerContinue)
#include "test_optimizercontinue.moc"
