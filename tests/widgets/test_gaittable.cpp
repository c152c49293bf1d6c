// SPDX-License-Identifier: GPL-3.0-or-later
// The gait table a researcher compares gaits in: its values are core's
// evaluate() of each gait (healthy, and under the scenarios it was trained
// on or the failure map's), sorted as numbers, exported as CSV; the robot's
// measured Δx comes from the Hardware dock as an undo step.
#include "gaits/gaitmeasurer.h"
#include "gaits/gaitsortproxy.h"
#include "gaits/gaittable.h"
#include "gaits/gaittablemodel.h"
#include "document/setrobotresultcommand.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"
#include "failures/failurepanel.h"
#include "hardware/robotresultbutton.h"

#include "cpg/travellingwave.h"
#include "fitness/evaluation.h"
#include "optim/bestgait.h"
#include "optim/optimizationrun.h"
#include "organism/gridfile.h"
#include "sim/simulator.h"

#include <QFile>
#include <QHeaderView>
#include <QLocale>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <numeric>

using namespace loco;

namespace {

constexpr int kWaitMs = 300000; // a loaded machine is slow; the test waits for the work, never times it

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

// A gait trained by a real (one-iteration) PSO run under every single
// failure of snake3: what the Optimizer dock adds after "all:1" training.
Gait trainedGait(const Organism &snake3)
{
    EvaluationSettings settings;
    settings.duration = 2.0;
    FailureTraining training = *FailureTraining::parse("all:1", 3);
    OptimizationRun run(LocomotionProblem(snake3, CpgKind::Sine, settings, SimConfig(), training), "pso", 1);
    Evaluator evaluator(2);
    run.step(evaluator);
    return bestGait(run);
}

Gait healthyGait(const Organism &snake3)
{
    Gait gait = gaitFor(snake3, CpgKind::Sine, travellingWave(3, -2, 0.5, 0.15));
    gait.duration = 3.0;
    gait.provenance.method = "ga";
    gait.provenance.seed = 3;
    gait.provenance.trueEvaluations = 600;
    return gait;
}

Evaluation evaluated(const Organism &organism, const Gait &gait, const FailureScenario &failures = {})
{
    const Simulator simulator(organism, gait.config, failures);
    return evaluate(simulator, gait.kind, gait.parameters, {gait.task, gait.weights, gait.duration});
}

QVariant sortValue(const GaitTableModel *model, int row, int column)
{
    return model->data(model->index(row, column), GaitTableModel::SortRole);
}

QString shown(const GaitTableModel *model, int row, int column)
{
    return model->data(model->index(row, column)).toString();
}

bool waitIdle(GaitTable &table)
{
    QSignalSpy idle(table.measurer(), &GaitMeasurer::idle);
    return idle.wait(kWaitMs);
}

// The view's column of `column` top to bottom, as the sort role gives it.
std::vector<QVariant> viewColumn(const GaitTable &table, int column)
{
    std::vector<QVariant> values;
    for (int row = 0; row < table.model()->rowCount(); ++row)
        values.push_back(table.model()->index(row, column).data(GaitTableModel::SortRole));
    return values;
}

} // namespace

class TestGaitTable : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void columnsShowCoresValuesForATrainedAndAHealthyGait()
    {
        const Organism snake3 = robot("snake3");
        StudioDocument doc;
        doc.setOrganism(snake3);
        const Gait trained = trainedGait(snake3);
        const Gait healthy = healthyGait(snake3);
        doc.addGait({QStringLiteral("pso all:1"), trained});
        doc.addGait({QStringLiteral("ga healthy"), healthy});
        GaitTable table(&doc);
        QVERIFY(waitIdle(table));
        const GaitTableModel *model = table.gaitModel();
        QCOMPARE(model->rowCount(), 3);
        QCOMPARE(model->headerData(GaitTableModel::DxColumn, Qt::Horizontal).toString(), QStringLiteral("Δx (m)"));
        QCOMPARE(model->headerData(GaitTableModel::HeadingColumn, Qt::Horizontal).toString(), QStringLiteral("Heading (°)"));
        QCOMPARE(model->headerData(GaitTableModel::BudgetColumn, Qt::Horizontal).toString(), QStringLiteral("Budget"));
        QVERIFY(model->headerData(GaitTableModel::WorstColumn, Qt::Horizontal, Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("trained on")));

        // The healthy gait: one healthy run, exactly as evaluate() scores it.
        const Evaluation h = evaluated(snake3, healthy);
        QCOMPARE(sortValue(model, 2, GaitTableModel::DxColumn).toDouble(), h.motion.dx);
        QCOMPARE(sortValue(model, 2, GaitTableModel::HeadingColumn).toDouble(), h.motion.dheading * 180 / std::numbers::pi);
        QCOMPARE(sortValue(model, 2, GaitTableModel::HealthyColumn).toDouble(), h.fitness);
        QCOMPARE(shown(model, 2, GaitTableModel::DxColumn), QString::number(h.motion.dx, 'f', 3));
        QCOMPARE(shown(model, 2, GaitTableModel::HealthyColumn), QString::number(h.fitness, 'f', 3));
        QCOMPARE(shown(model, 2, GaitTableModel::MethodColumn), QStringLiteral("ga, seed 3"));
        QCOMPARE(sortValue(model, 2, GaitTableModel::BudgetColumn).toDouble(), 600.0);
        // Trained on the healthy robot and not on the map yet: no worst case to show.
        QVERIFY(!sortValue(model, 2, GaitTableModel::WorstColumn).isValid());
        QCOMPARE(shown(model, 2, GaitTableModel::WorstColumn), QString());
        QVERIFY(model->data(model->index(2, GaitTableModel::WorstColumn), Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("failure map")));
        QVERIFY(!sortValue(model, 2, GaitTableModel::RobotColumn).isValid());

        // The trained gait: healthy values, and worst and mean over the four
        // scenarios it was trained on, never their sum.
        const Evaluation t = evaluated(snake3, trained);
        QCOMPARE(sortValue(model, 1, GaitTableModel::DxColumn).toDouble(), t.motion.dx);
        QCOMPARE(sortValue(model, 1, GaitTableModel::HealthyColumn).toDouble(), t.fitness);
        std::vector<double> under;
        for (const FailureScenario &s : stuckCombinations(3, 1))
            under.push_back(evaluated(snake3, trained, s).fitness);
        const double sum = std::accumulate(under.begin(), under.end(), 0.0);
        QCOMPARE(*trained.fitness, sum); // what the run recorded: the thesis's sum
        QCOMPARE(sortValue(model, 1, GaitTableModel::WorstColumn).toDouble(), *std::min_element(under.begin(), under.end()));
        QCOMPARE(sortValue(model, 1, GaitTableModel::MeanColumn).toDouble(), sum / 4);
        QCOMPARE(shown(model, 1, GaitTableModel::ScenariosColumn), QStringLiteral("training (4)"));
        QVERIFY(model->data(model->index(1, GaitTableModel::MeanColumn), Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("trained on (all:1)")));
        QCOMPARE(shown(model, 1, GaitTableModel::MethodColumn), QStringLiteral("pso, seed 1"));
        QCOMPARE(sortValue(model, 1, GaitTableModel::BudgetColumn).toDouble(), 80.0); // 20 particles × 4 scenarios
        const QString methodTip = model->data(model->index(1, GaitTableModel::MethodColumn), Qt::ToolTipRole).toString();
        QVERIFY2(methodTip.contains(QStringLiteral("the sum over its 4 training scenario")), qPrintable(methodTip));

        // The built-in wave's row too, with the document's physics.
        const Evaluation w = evaluated(snake3, doc.builtInWave()->gait);
        QCOMPARE(sortValue(model, 0, GaitTableModel::DxColumn).toDouble(), w.motion.dx);
        QCOMPARE(sortValue(model, 0, GaitTableModel::HealthyColumn).toDouble(), w.fitness);
        QVERIFY(!sortValue(model, 0, GaitTableModel::BudgetColumn).isValid()); // hand-set, no budget

        // Cached in the document, without making the project modified.
        QVERIFY(doc.results(gaitKey(healthy)) && doc.results(gaitKey(healthy))->healthy);
        QVERIFY(doc.undoStack()->isClean());
        // A gait for another shape is listed with nothing simulated.
        doc.addGait({QStringLiteral("snake4 wave"), travellingWaveGait(robot("snake4"))});
        QVERIFY(waitIdle(table));
        QVERIFY(!sortValue(model, 3, GaitTableModel::DxColumn).isValid());
    }

    void theFailureMapFillsWorstAndMeanOfHealthyTrainedGaits()
    {
        const Organism snake3 = robot("snake3");
        StudioDocument doc;
        doc.setOrganism(snake3);
        const Gait trained = trainedGait(snake3);
        const Gait healthy = healthyGait(snake3);
        doc.addGait({QStringLiteral("pso all:1"), trained});
        doc.addGait({QStringLiteral("ga healthy"), healthy});
        GaitTable table(&doc);
        FailurePanel failures(&doc);
        failures.setIncludeAllFittingGaits(true);
        failures.setMaxFailed(1);
        QVERIFY(waitIdle(table));
        QSignalSpy finished(&failures, &FailurePanel::evaluationFinished);
        QVERIFY(failures.evaluateCombinations());
        QVERIFY(finished.wait(kWaitMs));
        const FailureMatrix &matrix = failures.matrix();
        QCOMPARE(matrix.gaitNames.size(), std::size_t(2));
        const GaitTableModel *model = table.gaitModel();
        const std::vector<double> &column = matrix.fitness[1]; // the healthy gait
        QCOMPARE(sortValue(model, 2, GaitTableModel::WorstColumn).toDouble(), *std::min_element(column.begin(), column.end()));
        QCOMPARE(sortValue(model, 2, GaitTableModel::MeanColumn).toDouble(),
                 std::accumulate(column.begin(), column.end(), 0.0) / double(column.size()));
        QCOMPARE(shown(model, 2, GaitTableModel::ScenariosColumn), QStringLiteral("failure map (4)"));
        QVERIFY(model->data(model->index(2, GaitTableModel::WorstColumn), Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("failure map it was last evaluated on")));
        // The map's healthy row is the table's healthy fitness: one scoring.
        QCOMPARE(column[0], sortValue(model, 2, GaitTableModel::HealthyColumn).toDouble());
        // The trained gait stays judged on its training scenarios.
        QCOMPARE(shown(model, 1, GaitTableModel::ScenariosColumn), QStringLiteral("training (4)"));
        QVERIFY(doc.undoStack()->isClean());

        // A map over another duration says nothing about the gait's own.
        const double worst = sortValue(model, 2, GaitTableModel::WorstColumn).toDouble();
        failures.setEvaluationSeconds(1.0);
        QVERIFY(failures.evaluateCombinations());
        QVERIFY(finished.wait(kWaitMs));
        QCOMPARE(sortValue(model, 2, GaitTableModel::WorstColumn).toDouble(), worst);
    }

    void sortsEveryNumericColumnAsNumbers()
    {
        const Organism snake3 = robot("snake3");
        StudioDocument doc;
        doc.setOrganism(snake3);
        // Budgets and robot results whose text order is not their order.
        const long long budgets[] = {900, 12000, 30};
        const double robotDx[] = {-0.5, 10.25, -0.125};
        for (int i = 0; i < 3; ++i) {
            Gait gait = healthyGait(snake3);
            gait.parameters[0] = 0.05 * (i + 1); // three different gaits
            gait.provenance.trueEvaluations = budgets[i];
            doc.addGait({QStringLiteral("g%1").arg(i), gait});
            doc.undoStack()->push(new SetRobotResultCommand(&doc, gait, RobotResult{robotDx[i]}, [] { return QString(); }));
        }
        GaitTable table(&doc);
        table.resize(900, 300);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        QVERIFY(waitIdle(table));

        // A click on the header sorts ascending; the wave (no budget) goes last.
        QHeaderView *header = table.horizontalHeader();
        const int x = header->sectionViewportPosition(GaitTableModel::BudgetColumn) + header->sectionSize(GaitTableModel::BudgetColumn) / 2;
        QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
        QCOMPARE(header->sortIndicatorSection(), int(GaitTableModel::BudgetColumn));
        std::vector<QVariant> budget = viewColumn(table, GaitTableModel::BudgetColumn);
        QCOMPARE(budget[0].toDouble(), 30.0);
        QCOMPARE(budget[1].toDouble(), 900.0);
        QCOMPARE(budget[2].toDouble(), 12000.0);
        QVERIFY(!budget[3].isValid());
        // Selecting the first row chooses the gait shown there.
        table.selectRow(0);
        QCOMPARE(doc.currentGait(), 2);
        // Again: descending, the unknown still last.
        QTest::mouseClick(header->viewport(), Qt::LeftButton, {}, QPoint(x, header->height() / 2));
        budget = viewColumn(table, GaitTableModel::BudgetColumn);
        QCOMPARE(budget[0].toDouble(), 12000.0);
        QCOMPARE(budget[2].toDouble(), 30.0);
        QVERIFY(!budget[3].isValid());
        QCOMPARE(doc.currentGait(), 2); // the selection follows its gait
        QVERIFY(table.selectionModel()->isRowSelected(2));

        // Every numeric column sorts by its numbers.
        for (int column : {int(GaitTableModel::RobotColumn), int(GaitTableModel::DxColumn),
                           int(GaitTableModel::HeadingColumn), int(GaitTableModel::HealthyColumn)}) {
            for (Qt::SortOrder order : {Qt::AscendingOrder, Qt::DescendingOrder}) {
                table.sortByColumn(column, order);
                const std::vector<QVariant> values = viewColumn(table, column);
                std::vector<double> known;
                for (const QVariant &v : values)
                    if (v.isValid())
                        known.push_back(v.toDouble());
                QVERIFY2(known.size() >= 3, qPrintable(QString::number(column)));
                for (std::size_t i = 1; i < known.size(); ++i)
                    QVERIFY2(order == Qt::AscendingOrder ? known[i - 1] <= known[i] : known[i - 1] >= known[i],
                             qPrintable(QStringLiteral("column %1 row %2").arg(column).arg(i)));
                for (std::size_t i = known.size(); i < values.size(); ++i)
                    QVERIFY(!values[i].isValid()); // unknown values last
            }
        }
        table.sortByColumn(GaitTableModel::RobotColumn, Qt::AscendingOrder);
        const std::vector<QVariant> robot = viewColumn(table, GaitTableModel::RobotColumn);
        QCOMPARE(robot[0].toDouble(), -0.5);
        QCOMPARE(robot[1].toDouble(), -0.125);
        QCOMPARE(robot[2].toDouble(), 10.25);
        // The names sort as text (where the wave's name falls depends on the locale's collation).
        table.sortByColumn(GaitTableModel::NameColumn, Qt::DescendingOrder);
        QStringList names;
        for (const QVariant &v : viewColumn(table, GaitTableModel::NameColumn))
            names << v.toString();
        QVERIFY2(names.indexOf(QStringLiteral("g2")) < names.indexOf(QStringLiteral("g1"))
                     && names.indexOf(QStringLiteral("g1")) < names.indexOf(QStringLiteral("g0")),
                 qPrintable(names.join(QLatin1Char(' '))));
    }

    void exportsTheTableAsCsvWithFullPrecision()
    {
        const Organism snake3 = robot("snake3");
        StudioDocument doc;
        doc.setOrganism(snake3);
        const Gait trained = trainedGait(snake3);
        const Gait healthy = healthyGait(snake3);
        doc.addGait({QStringLiteral("pso, all:1 \"robust\""), trained});
        doc.addGait({QStringLiteral("ga healthy"), healthy});
        doc.undoStack()->push(new SetRobotResultCommand(&doc, healthy, RobotResult{0.1 + 0.2}, [] { return QString(); }));
        GaitTable table(&doc);
        QVERIFY(waitIdle(table));
        table.sortByColumn(GaitTableModel::HealthyColumn, Qt::DescendingOrder);
        // A decimal comma in the user's locale must not reach the file.
        const QLocale before;
        QLocale::setDefault(QLocale(QLocale::Czech, QLocale::CzechRepublic));
        const QString path = m_dir.filePath(QStringLiteral("gaits.csv"));
        const QString error = table.exportCsvTo(path);
        QLocale::setDefault(before);
        QVERIFY2(error.isEmpty(), qPrintable(error));

        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 4); // header, the wave, two gaits
        QCOMPARE(lines[0], QStringLiteral("name,cpg,dx_m,heading_deg,healthy_fitness,worst_fitness,mean_fitness,scenarios,"
                                          "scenario_source,duration_s,method,seed,true_evaluations,robot_dx_m"));
        const GaitTableModel *model = table.gaitModel();
        const std::vector<int> order = table.rowsInViewOrder();
        for (int i = 0; i < 3; ++i) {
            const int row = order[static_cast<std::size_t>(i)];
            QString line = lines[i + 1];
            // The quoted name: commas and quotes kept, quotes doubled.
            const QString name = model->data(model->index(row, GaitTableModel::NameColumn)).toString();
            if (name.contains(QLatin1Char(','))) {
                const QString quoted = QStringLiteral("\"pso, all:1 \"\"robust\"\"\"");
                QVERIFY2(line.startsWith(quoted + QLatin1Char(',')), qPrintable(line));
                line = QStringLiteral("name") + line.mid(quoted.size());
            }
            const QStringList fields = line.split(QLatin1Char(','));
            QCOMPARE(fields.size(), 14);
            // Every number reads back to exactly the table's value.
            const std::pair<int, int> numeric[] = {{2, GaitTableModel::DxColumn},    {3, GaitTableModel::HeadingColumn},
                                                   {4, GaitTableModel::HealthyColumn}, {5, GaitTableModel::WorstColumn},
                                                   {6, GaitTableModel::MeanColumn},  {12, GaitTableModel::BudgetColumn},
                                                   {13, GaitTableModel::RobotColumn}};
            for (const auto &[field, column] : numeric) {
                const QVariant expected = sortValue(model, row, column);
                if (!expected.isValid()) {
                    QCOMPARE(fields[field], QString());
                    continue;
                }
                bool ok = false;
                QCOMPARE(fields[field].toDouble(&ok), expected.toDouble());
                QVERIFY2(ok, qPrintable(fields[field]));
            }
        }
        const int healthyRow = model->rowOfGait(1);
        const int healthyLine = 1 + static_cast<int>(std::find(order.begin(), order.end(), healthyRow) - order.begin());
        QVERIFY2(lines[healthyLine].endsWith(QStringLiteral(",ga,3,600,0.30000000000000004")), qPrintable(lines[healthyLine]));
        const int trainedLine = 1 + static_cast<int>(std::find(order.begin(), order.end(), model->rowOfGait(0)) - order.begin());
        QVERIFY2(lines[trainedLine].contains(QStringLiteral(",4,training,2,pso,1,80,")), qPrintable(lines[trainedLine]));
        // The rows follow the view's order (healthy fitness, descending).
        double last = std::numeric_limits<double>::infinity();
        for (int i = 1; i <= 3; ++i) {
            const double f = lines[i].section(QLatin1Char(','), -10, -10).toDouble();
            QVERIFY(f <= last);
            last = f;
        }
    }

    // The Hardware dock's "Record robot's Δx…" is an undo step the table shows.
    void theRobotsResultIsRecordedAsAnUndoStep()
    {
        const Organism snake3 = robot("snake3");
        StudioDocument doc;
        doc.setOrganism(snake3);
        const Gait gait = healthyGait(snake3);
        doc.addGait({QStringLiteral("ga healthy"), gait});
        GaitTable table(&doc);
        RobotResultButton button(&doc);
        QVERIFY(!button.isEnabled());
        QVERIFY(!button.record(0.4)); // the robot holds no gait
        button.setGait(gait, QStringLiteral("ga healthy"));
        QVERIFY(button.isEnabled());
        QVERIFY(button.record(0.4127));
        const GaitTableModel *model = table.gaitModel();
        QCOMPARE(shown(model, 1, GaitTableModel::RobotColumn), QStringLiteral("0.413"));
        QCOMPARE(sortValue(model, 1, GaitTableModel::RobotColumn).toDouble(), 0.4127);
        QVERIFY(!doc.undoStack()->isClean());
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Record the robot's Δx 0.413 m for “ga healthy”"));
        doc.undoStack()->undo();
        QVERIFY(!sortValue(model, 1, GaitTableModel::RobotColumn).isValid());
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->redo();
        QCOMPARE(sortValue(model, 1, GaitTableModel::RobotColumn).toDouble(), 0.4127);
        button.setGait(std::nullopt, QString());
        QVERIFY(!button.isEnabled());
    }

private:
    QTemporaryDir m_dir;
};

QTEST_MAIN(TestGaitTable)
#include "test_gaittable.moc"
