// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 24, item 7: the Progress plot drew a 7-scenario sum and a single
// run's fitness on one axis. Runs whose fitness measures different things
// (healthy Eq. 4.1, a sum or mean over N failure scenarios, other weights)
// get axes of their own, each saying what it draws, with its own legend;
// runs that measure the same thing share one. Projects and checkpoints say
// what their runs measured; a history CSV does not, and its axis says so.
#include "document/projectfile.h"
#include "document/studiodocument.h"
#include "optim/evaluator.h"
#include "optimizer/fitnessaxes.h"
#include "optimizer/optimizerpanel.h"
#include "optimizer/progressplot.h"
#include "organism/gridfile.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include "plot/qcustomplotheader.h"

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

OptimizationRequest onePso()
{
    OptimizationRequest s;
    s.method = "pso";
    s.kind = CpgKind::Sine;
    s.seconds = 0.5;
    s.iterations = 1;
    s.threads = 2;
    return s;
}

// The line over the axis `graph` is drawn on.
QString axisLabel(const ProgressPlot &plot, const QCPGraph *graph)
{
    return plot.fitnessAxes().descriptionOf(graph->valueAxis()->axisRect());
}

// The legend entries of the legend that lists `graph`.
QStringList legendNames(const ProgressPlot &plot, const QCPGraph *graph)
{
    QStringList names;
    const QCPPlottableLegendItem *item = plot.fitnessAxes().legendItem(graph);
    if (!item)
        return names;
    const QCPLegend *legend = item->parentLegend();
    for (int i = 0; i < legend->itemCount(); ++i)
        if (auto *entry = qobject_cast<QCPPlottableLegendItem *>(legend->item(i)))
            names << entry->plottable()->name();
    return names;
}

} // namespace

class TestProgressObjectives : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void runsThatMeasureDifferentThingsGetTheirOwnAxes()
    {
        StudioDocument doc;
        doc.setOrganism(snake3());
        OptimizerPanel panel;
        ProgressPlot plot;
        panel.setDocument(&doc);
        panel.setProgressPlot(&plot);
        QSignalSpy finished(&panel, &OptimizerPanel::runFinished);
        const auto run = [&](const OptimizationRequest &request) {
            panel.setSettings(request);
            if (!panel.start())
                return -1;
            if (!finished.wait(60000))
                return -1;
            return plot.runIds().back();
        };

        const int healthy = run(onePso());
        OptimizationRequest trained = onePso();
        trained.failures = "all:1"; // healthy and each of the 3 modules stuck: 4 scenarios
        const int summed = run(trained);
        trained.aggregate = FailureTraining::Aggregate::Mean;
        const int averaged = run(trained);
        OptimizationRequest otherWeights = onePso();
        otherWeights.weights.b = 0.5;
        const int reweighted = run(otherWeights);
        OptimizationRequest again = onePso();
        again.seed = 2;
        const int healthyAgain = run(again);
        QVERIFY(healthy > 0 && summed > 0 && averaged > 0 && reweighted > 0 && healthyAgain > 0);
        plot.replotNow();

        QCPGraph *h = plot.bestGraph(healthy);
        QCPGraph *s = plot.bestGraph(summed);
        QCPGraph *m = plot.bestGraph(averaged);
        QCPGraph *w = plot.bestGraph(reweighted);
        QCPGraph *h2 = plot.bestGraph(healthyAgain);
        // Four objectives, four axes; the two healthy runs share one.
        QCOMPARE(plot.fitnessAxes().count(), 4);
        QVERIFY(h->valueAxis() != s->valueAxis());
        QVERIFY(s->valueAxis() != m->valueAxis());
        QVERIFY(h->valueAxis() != w->valueAxis());
        QCOMPARE(h2->valueAxis(), h->valueAxis());
        QCOMPARE(plot.meanGraph(summed)->valueAxis(), s->valueAxis());

        // Each axis says what it draws.
        QVERIFY2(axisLabel(plot, h).startsWith(QStringLiteral("Fitness: Eq. 4.1 · forward · a = 1, b = 2 · 0.5 s")),
                 qPrintable(axisLabel(plot, h)));
        QVERIFY2(axisLabel(plot, s).startsWith(QStringLiteral("Sum of Eq. 4.1 over 4 scenarios · forward")), qPrintable(axisLabel(plot, s)));
        QVERIFY2(axisLabel(plot, m).startsWith(QStringLiteral("Mean of Eq. 4.1 over 4 scenarios · forward")), qPrintable(axisLabel(plot, m)));
        QVERIFY2(axisLabel(plot, w).contains(QLatin1String("b = 0.5")), qPrintable(axisLabel(plot, w)));
        // And each legend lists the runs drawn on its axis, no others.
        QCOMPARE(legendNames(plot, h), (QStringList{plot.runName(healthy), plot.runName(healthyAgain)}));
        QCOMPARE(legendNames(plot, s), QStringList{plot.runName(summed)});
        QCOMPARE(legendNames(plot, m), QStringList{plot.runName(averaged)});
        QVERIFY(plot.fitnessAxes().isLegendVisible(s));
        if (const QByteArray shots = qgetenv("LOCO_SCREENSHOT_DIR"); !shots.isEmpty())
            QVERIFY(plot.exportTo(QString::fromLocal8Bit(shots) + QStringLiteral("/progress-objectives.png"), 900, 700));

        // The project keeps what each run measured: reopened, the same axes.
        const QString path = m_dir.filePath(QStringLiteral("objectives.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));
        StudioDocument back;
        ProgressPlot reopened;
        reopened.setDocument(&back);
        QVERIFY(!ProjectFile::load(path, back));
        QCOMPARE(reopened.runCount(), 5);
        QCOMPARE(reopened.fitnessAxes().count(), 4);
        const std::vector<int> ids = reopened.runIds();
        QCOMPARE(axisLabel(reopened, reopened.bestGraph(ids[1])), axisLabel(plot, s));
        QCOMPARE(reopened.bestGraph(ids[4])->valueAxis(), reopened.bestGraph(ids[0])->valueAxis());

        // Clear leaves one empty axis, which the next run takes.
        plot.clear();
        QCOMPARE(plot.fitnessAxes().count(), 1);
        QCOMPARE(plot.fitnessAxes().rect(0)->axis(QCPAxis::atLeft)->label(), QStringLiteral("Fitness"));
        QCOMPARE(plot.fitnessAxes().descriptionOf(plot.fitnessAxes().rect(0)), QString());
        const int afterClear = run(trained);
        QCOMPARE(plot.fitnessAxes().count(), 1);
        QVERIFY(axisLabel(plot, plot.bestGraph(afterClear)).startsWith(QLatin1String("Mean of Eq. 4.1 over 4 scenarios")));
    }

    void checkpointsSayWhatTheyMeasuredHistoryFilesDoNot()
    {
        OptimizationRequest trained = onePso();
        trained.failures = "all:1";
        const auto problem = trained.problem(snake3());
        QVERIFY(problem);
        OptimizationRun run(*problem, "pso", 3);
        Evaluator evaluator(2);
        QVERIFY(run.run(evaluator, RunBudget{1, 0}, {}));
        const QString ckpt = m_dir.filePath(QStringLiteral("trained.ckpt"));
        QVERIFY(saveCheckpointFile(run.checkpoint(), ckpt.toStdString()));
        const QString csv = m_dir.filePath(QStringLiteral("history.csv"));
        {
            std::ofstream out(csv.toStdString());
            out << ProgressRecord::csvHeader() << "\n" << run.history().front().csvRow() << "\n";
        }

        // With the robot at hand, all:1 is counted.
        StudioDocument doc;
        doc.setOrganism(snake3());
        ProgressPlot plot;
        plot.setDocument(&doc);
        QString error;
        const int fromCheckpoint = plot.openHistoryFile(ckpt, &error);
        QVERIFY2(fromCheckpoint > 0, qPrintable(error));
        QVERIFY2(axisLabel(plot, plot.bestGraph(fromCheckpoint)).startsWith(QLatin1String("Sum of Eq. 4.1 over 4 scenarios")),
                 qPrintable(axisLabel(plot, plot.bestGraph(fromCheckpoint))));
        const int fromCsv = plot.openHistoryFile(csv, &error);
        QVERIFY2(fromCsv > 0, qPrintable(error));
        QVERIFY(plot.bestGraph(fromCsv)->valueAxis() != plot.bestGraph(fromCheckpoint)->valueAxis());
        QVERIFY2(axisLabel(plot, plot.bestGraph(fromCsv)).contains(QLatin1String("not recorded")),
                 qPrintable(axisLabel(plot, plot.bestGraph(fromCsv))));

        // Another robot's checkpoint: the training is named, not counted.
        ProgressPlot alone;
        const int elsewhere = alone.openHistoryFile(ckpt, &error);
        QVERIFY2(elsewhere > 0, qPrintable(error));
        QVERIFY2(axisLabel(alone, alone.bestGraph(elsewhere)).startsWith(QLatin1String("Sum of Eq. 4.1 over the scenarios of all:1")),
                 qPrintable(axisLabel(alone, alone.bestGraph(elsewhere))));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_MAIN(TestProgressObjectives)
#include "test_progressobjectives.moc"
