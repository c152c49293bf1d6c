// SPDX-License-Identifier: GPL-3.0-or-later
// The optimizer panel, its background job and the progress plot, driven
// offscreen: a short PSO run started, paused, resumed and finished with the
// buttons while the GUI thread stays responsive; the best gait lands in the
// document; runs overlay in the plot, which exports to PNG, SVG and PDF;
// history CSVs and checkpoints load; the job's destructor is prompt.
#include "optim/bestgait.h"
#include "optim/evaluator.h"
#include "optimizer/historyfile.h"
#include "optimizer/optimizationjob.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "organism/gridfile.h"
#include "document/studiodocument.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QHBoxLayout>
#include <QImage>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <QTimer>
#include <QWheelEvent>
#include <QtTest/qtestspontaneevent.h>
#include "plot/qcustomplotheader.h"

#include <algorithm>
#include <fstream>

using namespace loco;

namespace {

Organism snake3()
{
    const GridParseResult r = loadGridFile(LOCO_SOURCE_DIR "/robots/snake3.grid");
    if (!r.ok())
        qFatal("cannot load snake3.grid");
    return r.organism;
}

OptimizationRequest shortPso(int iterations)
{
    OptimizationRequest s;
    s.method = "pso";
    s.kind = CpgKind::Sine;
    s.seconds = 1;
    s.iterations = iterations;
    s.threads = 2;
    return s;
}

// A 10 ms GUI-thread timer: the longest time between two of its ticks is
// how long the event loop was blocked.
class GapMeter final
{
public:
    GapMeter()
    {
        m_timer.setInterval(10);
        QObject::connect(&m_timer, &QTimer::timeout, [this] {
            m_worst = std::max(m_worst, m_clock.restart());
        });
        m_clock.start();
        m_timer.start();
    }
    qint64 worstMs() const { return m_worst; }
    void skip() { m_clock.restart(); } // after the test itself blocked the loop (a screenshot)

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    qint64 m_worst = 0;
};

QPushButton *button(QWidget &panel, const char *name)
{
    auto *b = panel.findChild<QPushButton *>(QLatin1String(name));
    if (!b)
        qFatal("no button %s", name);
    return b;
}

// Notches of the mouse wheel over `widget`'s centre, as the window system
// delivers them: spontaneous and through notify(), as QTest sends mouse
// clicks, so an ignored event goes on to the parents.
void wheelNotch(QWidget *widget, int notches = 1)
{
    const QPointF local = QRectF(widget->rect()).center();
    QWheelEvent event(local, widget->mapToGlobal(local), QPoint(), QPoint(0, 120 * notches), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QSpontaneKeyEvent::setSpontaneous(&event);
    qApp->notify(widget, &event);
}

} // namespace

class TestOptimizer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void fitnessEstimationFloorReachesTheOptimizer()
    {
        // P'_E reaches the optimizer through the factory.
        OptimizationRequest fe = shortPso(1);
        fe.method = "fe-pso";
        fe.trueEvaluationFloor = 0.3;
        OptimizationJob job(snake3(), fe);
        QVERIFY2(job.isValid(), qPrintable(job.errorString()));
        QVERIFY2(job.settingsText().contains(QLatin1String("trueEvaluationFloor=0.3")), qPrintable(job.settingsText()));
        QVERIFY2(job.settingsText().contains(QLatin1String("rMin=0.8")), qPrintable(job.settingsText())); // Table 4.1, snake3 sine
    }

    void startDisabledForInvalidOrganism()
    {
        StudioDocument doc; // no cells: not a valid robot
        QVERIFY(!doc.organism());
        OptimizerPanel panel;
        panel.setDocument(&doc);
        QPushButton *start = button(panel, "startButton");
        QVERIFY(!start->isEnabled());
        QVERIFY2(start->toolTip().contains(QLatin1String("not valid")), qPrintable(start->toolTip()));
        QVERIFY(!panel.start());
        QVERIFY(!panel.job());
        doc.setOrganism(snake3());
        QVERIFY(start->isEnabled());
        QVERIFY(!button(panel, "pauseButton")->isEnabled());
        QVERIFY(!button(panel, "resumeButton")->isEnabled());
        QVERIFY(!button(panel, "stopButton")->isEnabled());
    }

    void formDefaultsFollowTheThesis()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        OptimizerPanel panel;
        panel.setDocument(&doc);
        const OptimizationRequest defaults = panel.settings();
        // The measured default method (docs/gaits.md); the thesis's budget and evaluation time.
        QCOMPARE(defaults.method, std::string(kDefaultMethod));
        QCOMPARE(defaults.structuredStarts, kDefaultStructuredStarts);
        QCOMPARE(defaults.iterations, 30);
        QCOMPARE(defaults.seconds, 10.0);
        QCOMPARE(defaults.seed, std::uint64_t(1));
        QCOMPARE(defaults.failures, std::string("none"));
        auto *method = panel.findChild<QComboBox *>(QStringLiteral("methodCombo"));
        auto *cpg = panel.findChild<QComboBox *>(QStringLiteral("cpgCombo"));
        auto *rMin = panel.findChild<QDoubleSpinBox *>(QStringLiteral("rMinSpin"));
        auto *floor = panel.findChild<QDoubleSpinBox *>(QStringLiteral("floorSpin"));
        QVERIFY(method && cpg && rMin && floor);
        auto *starts = panel.findChild<QComboBox *>(QStringLiteral("startsCombo"));
        QVERIFY(starts && starts->isEnabled());
        method->setCurrentIndex(method->findData(QStringLiteral("pso")));
        QVERIFY(!starts->isEnabled()); // structured starts are CMA-ES's
        QVERIFY(!panel.settings().structuredStarts);
        // A wall-clock budget, kept apart from the other kinds' values.
        auto *budgetKind = panel.findChild<QComboBox *>(QStringLiteral("budgetKindCombo"));
        QVERIFY(budgetKind);
        budgetKind->setCurrentIndex(budgetKind->findData(QStringLiteral("minutes")));
        QCOMPARE(panel.settings().minutes, 10.0);
        QCOMPARE(panel.settings().iterations, 0);
        budgetKind->setCurrentIndex(budgetKind->findData(QStringLiteral("iterations")));
        QCOMPARE(panel.settings().iterations, 30);
        QCOMPARE(panel.settings().minutes, 0.0);
        auto *mirror = panel.findChild<QCheckBox *>(QStringLiteral("mirrorCheck"));
        QVERIFY(mirror && mirror->isEnabled() && !mirror->isChecked()); // sine: offered, off by default
        mirror->setChecked(true);
        QVERIFY(panel.settings().mirrorSharing);
        cpg->setCurrentIndex(cpg->findData(QStringLiteral("nonlinear")));
        QVERIFY(!mirror->isEnabled());
        QVERIFY(!panel.settings().mirrorSharing); // sine only
        cpg->setCurrentIndex(cpg->findData(QStringLiteral("sine")));
        mirror->setChecked(false);
        QVERIFY(!rMin->isEnabled()); // PSO has no r_min
        method->setCurrentIndex(method->findData(QStringLiteral("fe-pso")));
        QVERIFY(rMin->isEnabled());
        QCOMPARE(rMin->value(), 0.8); // Table 4.1: snake3, FE-PSO, sine
        QCOMPARE(floor->value(), 0.6);
        cpg->setCurrentIndex(cpg->findData(QStringLiteral("nonlinear")));
        QCOMPARE(rMin->value(), 0.9);
        method->setCurrentIndex(method->findData(QStringLiteral("fe-ga")));
        QCOMPARE(rMin->value(), 0.65);
        QVERIFY(!panel.settings().rMin); // untouched: the factory applies Table 4.1 itself
        rMin->setValue(0.5);             // the user's value sticks
        cpg->setCurrentIndex(cpg->findData(QStringLiteral("sine")));
        QCOMPARE(rMin->value(), 0.5);
        QCOMPARE(panel.settings().rMin, std::optional<double>(0.5));

        // Scenarios from the failure panel replace the mode.
        panel.setTrainingScenarios({*FailureScenario::parse("1:stuck=0", 3)});
        QVERIFY(panel.settings().scenarios);
        // The combo ("none") would contradict them: it gives way to a line
        // naming them.
        auto *combo = panel.findChild<QComboBox *>(QStringLiteral("failuresCombo"));
        QVERIFY(combo->isHidden());
        bool named = false;
        for (QLabel *label : panel.findChildren<QLabel *>())
            named = named || (!label->isHidden() && label->text().contains(QStringLiteral("1:stuck=0")));
        QVERIFY(named);
        panel.clearTrainingScenarios();
        QVERIFY(!panel.settings().scenarios);
        QVERIFY(!combo->isHidden());
    }

    void runPauseResumeFinishFromThePanel()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        QWidget host;
        auto *layout = new QHBoxLayout(&host);
        auto *panel = new OptimizerPanel(&host);
        auto *plot = new ProgressPlot(&host);
        layout->addWidget(panel);
        layout->addWidget(plot, 1);
        panel->setDocument(&doc);
        panel->setProgressPlot(plot);
        host.resize(1280, 760);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));

        const OptimizationRequest settings = shortPso(6);
        panel->setSettings(settings);
        QVERIFY(panel->settings() == settings);
        const QString checkpoint = m_dir.filePath(QStringLiteral("panel.ckpt"));
        panel->setCheckpointPath(checkpoint);

        QPushButton *start = button(*panel, "startButton");
        QPushButton *pause = button(*panel, "pauseButton");
        QPushButton *resume = button(*panel, "resumeButton");
        QPushButton *stop = button(*panel, "stopButton");
        QVERIFY(start->isEnabled());

        std::vector<ProgressRecord> records;
        QObject context;
        connect(panel, &OptimizerPanel::jobStarted, &context, [&](OptimizationJob *job) {
            connect(job, &OptimizationJob::progress, &context, [&](const ProgressRecord &r) {
                records.push_back(r);
                if (records.size() == 2)
                    QTest::mouseClick(pause, Qt::LeftButton); // holds after the iteration in flight
            });
        });
        QSignalSpy improved(panel, &OptimizerPanel::bestGaitChanged);
        QSignalSpy runFinished(panel, &OptimizerPanel::runFinished);

        GapMeter gaps;
        QTest::mouseClick(start, Qt::LeftButton);
        OptimizationJob *job = panel->job();
        QVERIFY(job);
        QSignalSpy paused(job, &OptimizationJob::paused);
        QSignalSpy finished(job, &OptimizationJob::finished);
        QVERIFY(!start->isEnabled());
        QVERIFY(pause->isEnabled());
        QVERIFY(stop->isEnabled());

        QVERIFY(paused.wait(20000));
        QVERIFY2(finished.isEmpty(), "the run ended before the pause took effect");
        const std::size_t held = records.size();
        qInfo("paused after %zu records", held);
        QVERIFY(held >= 2 && held < 6);
        QCOMPARE(job->state(), OptimizationJob::State::Paused);
        QVERIFY(!pause->isEnabled());
        QVERIFY(resume->isEnabled());
        QVERIFY(stop->isEnabled());
        QVERIFY(!start->isEnabled());
        // The paused run's state is on disk.
        std::vector<ProgressRecord> saved;
        QString error;
        QVERIFY2(loadCheckpointHistory(checkpoint, saved, &error), qPrintable(error));
        QCOMPARE(saved.size(), held);
        // Nothing arrives while paused.
        QTest::qWait(800);
        if (const QByteArray shots = qgetenv("LOCO_SCREENSHOT_DIR"); !shots.isEmpty()) {
            host.grab().save(QString::fromLocal8Bit(shots) + QStringLiteral("/optimizer-paused.png"));
            gaps.skip();
        }
        QCOMPARE(records.size(), held);
        QVERIFY(finished.isEmpty());

        QTest::mouseClick(resume, Qt::LeftButton);
        QCOMPARE(job->state(), OptimizationJob::State::Running);
        QVERIFY(finished.wait(30000));
        QCOMPARE(finished.first().first().toBool(), true);
        // Reported, not asserted: how smooth the GUI stays is a measurement
        // (locostudio --measure-performance, docs/performance.md), and a
        // loaded machine stretches any gap.
        qInfo("worst GUI gap during the run: %lld ms", static_cast<long long>(gaps.worstMs()));

        QCOMPARE(records.size(), std::size_t(6));
        for (std::size_t i = 0; i < records.size(); ++i)
            QCOMPARE(records[i].iteration, static_cast<int>(i) + 1);
        QCOMPARE(records.back().trueEvaluations, 120ll); // 20 particles × 6
        // The best gait is in the document with the last record's best.
        QCOMPARE(runFinished.size(), 1);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(runFinished.first().at(1).toInt(), 0);
        QCOMPARE(doc.gaits().front().name, QStringLiteral("pso sine #1"));
        const Gait &gait = doc.gaits().front().gait;
        QVERIFY(gait.fitness);
        QCOMPARE(*gait.fitness, records.back().bestFitness);
        QCOMPARE(gait.organismName, std::string("snake3"));
        QVERIFY(!improved.isEmpty());
        QCOMPARE(*improved.last().first().value<Gait>().fitness, records.back().bestFitness);
        // Controls are back to idle.
        QVERIFY(start->isEnabled());
        QVERIFY(!pause->isEnabled());
        QVERIFY(!resume->isEnabled());
        QVERIFY(!stop->isEnabled());

        // The plot got every record.
        QCOMPARE(plot->runCount(), 1);
        const int first = plot->runIds().front();
        QCOMPARE(plot->bestGraph(first)->dataCount(), 6);
        QCOMPARE(plot->meanGraph(first)->dataCount(), 6);
        QCOMPARE(plot->trueCountGraph(first)->dataCount(), 6);
        QCOMPARE(plot->trueCountGraph(first)->data()->at(0)->value, 20.0);
        QCOMPARE(plot->runSettings(first), job->settingsText());

        // A second run overlays a second series.
        OptimizationRequest second = shortPso(3);
        second.seed = 2;
        panel->setSettings(second);
        QTest::mouseClick(start, Qt::LeftButton);
        QSignalSpy secondFinished(panel->job(), &OptimizationJob::finished);
        QVERIFY(secondFinished.wait(30000));
        QCOMPARE(plot->runCount(), 2);
        QCOMPARE(plot->customPlot()->legend->itemCount(), 2);
        QCOMPARE(plot->bestGraph(plot->runIds().back())->dataCount(), 3);
        QCOMPARE(doc.gaits().size(), std::size_t(2));
        QCOMPARE(doc.gaits().back().name, QStringLiteral("pso sine #2"));

        // Exports.
        plot->replotNow();
        const QString png = m_dir.filePath(QStringLiteral("plot.png"));
        const QString svg = m_dir.filePath(QStringLiteral("plot.svg"));
        const QString pdf = m_dir.filePath(QStringLiteral("plot.PDF"));
        QVERIFY(plot->exportTo(png));
        QVERIFY(plot->exportTo(svg));
        QVERIFY(plot->exportTo(pdf));
        QVERIFY(!plot->exportTo(m_dir.filePath(QStringLiteral("plot.bmpx"))));
        QImage image(png);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), plot->customPlot()->size());
        for (const QString &path : {svg, pdf}) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(f.size() > 1000, qPrintable(path));
            const QByteArray head = f.read(64);
            if (path == svg)
                QVERIFY2(head.startsWith("<?xml") || head.startsWith("<svg"), head.constData());
            else
                QVERIFY(head.startsWith("%PDF"));
        }

        if (const QByteArray shots = qgetenv("LOCO_SCREENSHOT_DIR"); !shots.isEmpty()) {
            QTest::qWait(150); // let the queued replot land
            host.grab().save(QString::fromLocal8Bit(shots) + QStringLiteral("/optimizer-panel.png"));
            QFile::copy(svg, QString::fromLocal8Bit(shots) + QStringLiteral("/optimizer-plot.svg"));
            QFile::copy(pdf, QString::fromLocal8Bit(shots) + QStringLiteral("/optimizer-plot.pdf"));
        }
    }

    void stopButtonEndsRunAndKeepsBest()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        OptimizerPanel panel;
        panel.setDocument(&doc);
        panel.setSettings(shortPso(100000));
        QObject context;
        connect(&panel, &OptimizerPanel::jobStarted, &context, [&](OptimizationJob *job) {
            connect(job, &OptimizationJob::progress, &context, [&] {
                if (button(panel, "stopButton")->isEnabled())
                    QTest::mouseClick(button(panel, "stopButton"), Qt::LeftButton);
            });
        });
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QSignalSpy finished(panel.job(), &OptimizationJob::finished);
        QVERIFY(finished.wait(30000));
        QCOMPARE(finished.first().first().toBool(), false);
        QVERIFY(panel.job()->history().size() < 10);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(*doc.gaits().front().gait.fitness, panel.job()->history().back().bestFitness);
    }

    // Optimizer depth: the method's coefficients in the form reach the run,
    // repeats of one setting run with seeds S, S+1, …, the plot draws their
    // median and quartile band, and the best run's gait is added with the
    // series in its provenance.
    void repeatsDrawTheirSpreadAndAddTheBestRun()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        OptimizerPanel panel;
        ProgressPlot plot;
        panel.setDocument(&doc);
        panel.setProgressPlot(&plot);
        OptimizationRequest s = shortPso(2);
        s.seconds = 0.5;
        panel.setSettings(s);
        auto *population = panel.findChild<QDoubleSpinBox *>(QStringLiteral("populationSpin"));
        auto *sigma0 = panel.findChild<QDoubleSpinBox *>(QStringLiteral("sigma0Spin"));
        auto *repeats = panel.findChild<QSpinBox *>(QStringLiteral("repeatsSpin"));
        QVERIFY(population && sigma0 && repeats);
        QCOMPARE(population->value(), 20.0); // the thesis's swarm until edited
        QVERIFY(population->isVisibleTo(&panel));
        QVERIFY(!sigma0->isVisibleTo(&panel)); // CMA-ES's, not PSO's
        QVERIFY(!panel.settings().coefficients.population);
        population->setValue(6);
        QCOMPARE(panel.settings().coefficients.population.value_or(0), 6);
        repeats->setValue(3);

        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        QTest::mouseClick(button(panel, "startButton"), Qt::LeftButton);
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.size(), 1); // one result for the series, not one per repeat
        QCOMPARE(finished.first().at(0).toBool(), true);

        QCOMPARE(doc.gaits().size(), std::size_t(1));
        const Gait &best = doc.gaits().front().gait;
        QVERIFY2(best.provenance.settings.find("particles=6") != std::string::npos, best.provenance.settings.c_str());
        QVERIFY2(best.provenance.settings.find("repeats=3 seeds=1..3") != std::string::npos, best.provenance.settings.c_str());
        QCOMPARE(plot.runCount(), 3);
        std::vector<double> finals;
        for (int i = 0; i < 3; ++i) {
            const int id = plot.runIds()[std::size_t(i)];
            QVERIFY2(plot.runSettings(id).contains(QStringLiteral("seed=%1").arg(i + 1)), qPrintable(plot.runSettings(id)));
            QCOMPARE(plot.bestGraph(id)->dataCount(), 2);
            finals.push_back((plot.bestGraph(id)->data()->constEnd() - 1)->value);
        }
        QCOMPARE(*best.fitness, *std::max_element(finals.begin(), finals.end()));
        // The spread is another entry (its id follows no run's), drawn over all three.
        int spread = 1;
        while (spread < 10 && !plot.spreadMedianGraph(spread))
            ++spread;
        QCPGraph *median = plot.spreadMedianGraph(spread);
        QVERIFY(median);
        QVERIFY(median->dataCount() >= 2);
        std::sort(finals.begin(), finals.end());
        QCOMPARE((median->data()->constEnd() - 1)->value, finals[1]);
        for (int i = 0; i < median->dataCount(); ++i) {
            QVERIFY(plot.spreadLowerGraph(spread)->data()->at(i)->value <= median->data()->at(i)->value);
            QVERIFY(median->data()->at(i)->value <= plot.spreadUpperGraph(spread)->data()->at(i)->value);
        }
        QVERIFY2(median->name().contains(QLatin1String("(runs: 3)")), qPrintable(median->name()));
        QVERIFY2(panel.statusText().contains(QLatin1String("median")), qPrintable(panel.statusText()));

        // "Thesis values" forgets the edit.
        QTest::mouseClick(panel.findChild<QPushButton *>(QStringLiteral("thesisValuesButton")), Qt::LeftButton);
        QCOMPARE(population->value(), 20.0);
        QVERIFY(panel.settings().coefficients.isEmpty());
    }

    void destructorDuringRunIsPromptAndClean()
    {
        int delivered = 0;
        QObject receiver;
        auto job = std::make_unique<OptimizationJob>(snake3(), shortPso(100000));
        connect(job.get(), &OptimizationJob::progress, &receiver, [&] { ++delivered; });
        QSignalSpy progress(job.get(), &OptimizationJob::progress);
        QVERIFY(job->start());
        QVERIFY(progress.wait(20000));
        QElapsedTimer clock;
        clock.start();
        job.reset();
        const qint64 running = clock.elapsed();
        qInfo("destructor of a running job took %lld ms", static_cast<long long>(running));
        QVERIFY2(running < 3000, qPrintable(QString::number(running)));
        const int seen = delivered;
        QTest::qWait(300);
        QCOMPARE(delivered, seen); // nothing posted by the worker arrives after the job is gone

        // And while paused: the worker is woken, not waited for forever.
        job = std::make_unique<OptimizationJob>(snake3(), shortPso(100000));
        QSignalSpy paused(job.get(), &OptimizationJob::paused);
        QSignalSpy started(job.get(), &OptimizationJob::progress);
        QVERIFY(job->start());
        QVERIFY(started.wait(20000));
        job->pause();
        QVERIFY(paused.wait(20000));
        clock.restart();
        job.reset();
        qInfo("destructor of a paused job took %lld ms", static_cast<long long>(clock.elapsed()));
        QVERIFY(clock.elapsed() < 1000);
    }

    void historyCsvAndCheckpointLoad()
    {
        // A checkpoint and a history CSV as the CLI writes them.
        LocomotionProblem problem(snake3(), CpgKind::Sine, shortPso(1).evaluationSettings(), SimConfig(), FailureTraining());
        OptimizationRun run(problem, "pso", 5);
        Evaluator evaluator(2);
        QVERIFY(run.run(evaluator, RunBudget{2, 0}, {}));
        const QString ckpt = m_dir.filePath(QStringLiteral("cli.ckpt"));
        QVERIFY(saveCheckpointFile(run.checkpoint(), ckpt.toStdString()));
        const QString csv = m_dir.filePath(QStringLiteral("history.csv"));
        {
            std::ofstream out(csv.toStdString());
            out << ProgressRecord::csvHeader() << "\n";
            for (const ProgressRecord &r : run.history())
                out << r.csvRow() << "\n";
        }
        std::vector<ProgressRecord> records;
        QString error;
        QVERIFY2(loadHistoryCsv(csv, records, &error), qPrintable(error));
        QCOMPARE(records.size(), std::size_t(2));
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE(records[i].iteration, run.history()[i].iteration);
            QCOMPARE(records[i].trueEvaluations, run.history()[i].trueEvaluations);
            QCOMPARE(records[i].bestFitness, run.history()[i].bestFitness); // %.17g round-trips
            QCOMPARE(records[i].meanFitness, run.history()[i].meanFitness);
        }
        std::vector<ProgressRecord> fromCheckpoint;
        QString description;
        QVERIFY2(loadCheckpointHistory(ckpt, fromCheckpoint, &error, &description), qPrintable(error));
        QCOMPARE(fromCheckpoint.size(), std::size_t(2));
        QCOMPARE(fromCheckpoint.back().bestFitness, run.history().back().bestFitness);
        QVERIFY(description.contains(QLatin1String("method=pso")));

        // Bad input is refused with the line.
        const QString broken = m_dir.filePath(QStringLiteral("broken.csv"));
        {
            std::ofstream out(broken.toStdString());
            out << ProgressRecord::csvHeader() << "\n" << run.history()[0].csvRow() << "\n1,2,x\n";
        }
        QVERIFY(!loadHistoryCsv(broken, records, &error));
        QVERIFY2(error.contains(QLatin1String("broken.csv:3:")), qPrintable(error));
        QVERIFY(!loadCheckpointHistory(csv, records, &error)); // a CSV is not a checkpoint

        ProgressPlot plot;
        const int a = plot.openHistoryFile(csv, &error);
        QVERIFY2(a >= 0, qPrintable(error));
        const int b = plot.openHistoryFile(ckpt, &error);
        QVERIFY2(b >= 0, qPrintable(error));
        QCOMPARE(plot.runCount(), 2);
        QCOMPARE(plot.bestGraph(a)->dataCount(), 2);
        QCOMPARE(plot.bestGraph(b)->dataCount(), 2);
        QCOMPARE(plot.runName(a), QStringLiteral("history"));
        plot.clear();
        QCOMPARE(plot.runCount(), 0);
        QCOMPARE(plot.customPlot()->graphCount(), 0);

        // The panel continues the crashed run from its checkpoint.
        StudioDocument doc;
        doc.setOrganism(snake3());
        OptimizerPanel panel;
        panel.setDocument(&doc);
        panel.setProgressPlot(&plot);
        OptimizationRequest longer = shortPso(4);
        longer.seed = 99; // replaced by the checkpoint's
        panel.setSettings(longer);
        QVERIFY(panel.startFromCheckpoint(ckpt));
        QCOMPARE(panel.settings().seed, std::uint64_t(5));
        QSignalSpy finished(panel.job(), &OptimizationJob::finished);
        QVERIFY(finished.wait(30000));
        QCOMPARE(finished.first().first().toBool(), true);
        QCOMPARE(panel.job()->history().size(), std::size_t(4));
        QCOMPARE(panel.job()->history()[1].bestFitness, run.history()[1].bestFitness);
        QCOMPARE(plot.bestGraph(plot.runIds().back())->dataCount(), 4);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        // Same as an uninterrupted run of 4 iterations.
        OptimizationRun whole(problem, "pso", 5);
        QVERIFY(whole.run(evaluator, RunBudget{4, 0}, {}));
        QCOMPARE(*doc.gaits().front().gait.fitness, whole.history().back().bestFitness);
        QCOMPARE(doc.gaits().front().gait.parameters, bestGait(whole).parameters);

        // A checkpoint of another problem is refused, nothing started.
        OptimizationRun other(LocomotionProblem(snake3(), CpgKind::Nonlinear, shortPso(1).evaluationSettings(), SimConfig(),
                                                FailureTraining()),
                              "pso", 5);
        QVERIFY(other.run(evaluator, RunBudget{1, 0}, {}));
        const QString otherCkpt = m_dir.filePath(QStringLiteral("other.ckpt"));
        QVERIFY(saveCheckpointFile(other.checkpoint(), otherCkpt.toStdString()));
        StudioDocument snake5;
        snake5.setOrganism(loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism);
        panel.setDocument(&snake5);
        QSignalSpy errors(&panel, &OptimizerPanel::errorOccurred);
        QVERIFY(!panel.startFromCheckpoint(otherCkpt));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.first().first().toString().contains(QLatin1String("another problem")),
                 qPrintable(errors.first().first().toString()));
    }


    // Issue 24: three wheel notches over the Seed field, without a click,
    // turned seed 1 into 4 and left the title clean. Over an unfocused
    // field the wheel scrolls the dock; a clicked field turns as before.
    void theWheelScrollsTheFormUntilAFieldIsClicked()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        QWidget host;
        auto *layout = new QHBoxLayout(&host);
        auto *panel = new OptimizerPanel(&host);
        layout->addWidget(panel);
        panel->setDocument(&doc);
        host.resize(420, 300); // the form scrolls
        host.show();
        QApplication::setActiveWindow(&host);
        QVERIFY(QTest::qWaitForWindowActive(&host));
        auto *seed = panel->findChild<QSpinBox *>(QStringLiteral("seedSpin"));
        auto *scroll = panel->findChild<QScrollArea *>();
        QVERIFY(seed && scroll);
        QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
        scroll->ensureWidgetVisible(seed);
        const int scrolled = scroll->verticalScrollBar()->value();
        QVERIFY(scrolled > 0); // there is room to scroll up
        QVERIFY(!seed->hasFocus());

        // The wheel lands on what is under the pointer: the spin box's editor.
        QWidget *underPointer = seed->childAt(seed->rect().center());
        QVERIFY(underPointer);
        for (int i = 0; i < 3; ++i)
            wheelNotch(underPointer);
        QCOMPARE(seed->value(), 1);
        QCOMPARE(doc.settings().request.seed, std::uint64_t(1));
        QVERIFY(doc.undoStack()->isClean());
        QVERIFY(scroll->verticalScrollBar()->value() < scrolled); // the dock scrolled instead
        QVERIFY(!seed->hasFocus()); // and the wheel gave it no focus

        // Clicked, it has the focus: now the wheel is for it.
        scroll->ensureWidgetVisible(seed);
        QTest::mouseClick(seed->childAt(seed->rect().center()), Qt::LeftButton);
        QVERIFY(seed->hasFocus());
        wheelNotch(seed->childAt(seed->rect().center()));
        QCOMPARE(seed->value(), 2);
        QCOMPARE(doc.settings().request.seed, std::uint64_t(2));
        QVERIFY(!doc.undoStack()->isClean());
    }

private:
    QTemporaryDir m_dir;
};

QTEST_MAIN(TestOptimizer)
#include "test_optimizer.moc"
