// SPDX-License-Identifier: GPL-3.0-or-later
// Gait table, parameter editor, amplitude spectrum and signals plot. Set
// LOCO_GRAB_DIR to also write a PNG of the signals plot there.
#include "gaits/gaittable.h"
#include "gaits/gaittablemodel.h"
#include "gaits/parametereditor.h"
#include "failures/signalsplot.h"
#include "sim/spectrum.h"
#include "document/wavegait.h"
#include "modulepalette.h"
#include "document/studiodocument.h"

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"
#include "sim/simulator.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QUndoStack>
#include <QTest>
#include "plot/qcustomplotheader.h"

#include <cmath>
#include <numbers>
#include <thread>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

// snake5 with a scored wave, a PSO gait and a gait for snake4.
void fill(StudioDocument &doc)
{
    const Organism snake5 = robot("snake5");
    doc.setOrganism(snake5);
    Gait wave = travellingWaveGait(snake5);
    wave.fitness = 0.3522;
    doc.addGait({QStringLiteral("wave"), wave});
    Gait pso = gaitFor(snake5, CpgKind::Sine, travellingWave(5, -2, 0.5, 0.15));
    pso.fitness = -0.125;
    pso.provenance.method = "pso";
    pso.provenance.seed = 7;
    doc.addGait({QStringLiteral("pso #7"), pso});
    Gait other = travellingWaveGait(robot("snake4"));
    other.fitness = 0.19;
    doc.addGait({QStringLiteral("snake4 wave"), other});
}

std::vector<double> sine(double amplitude, double frequency, double rate, double seconds)
{
    std::vector<double> x(static_cast<std::size_t>(std::lround(rate * seconds)));
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = amplitude * std::sin(2 * std::numbers::pi * frequency * double(i) / rate + 0.3);
    return x;
}

} // namespace

class TestGaitSignals : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void gaitTableListsGaitsAndMarksOtherShapes()
    {
        StudioDocument doc;
        fill(doc);
        GaitTable table(&doc);
        const GaitTableModel *model = table.gaitModel();
        QCOMPARE(model->rowCount(), 4); // the built-in wave, then the three gaits
        QCOMPARE(model->columnCount(), int(GaitTableModel::ColumnCount));
        auto cell = [&](int row, int column, int role = Qt::DisplayRole) {
            return model->data(model->index(row, column), role);
        };
        // The wave that plays when no gait is chosen is listed first.
        QCOMPARE(cell(0, GaitTableModel::NameColumn).toString(), QStringLiteral("Travelling wave (built in)"));
        QCOMPARE(cell(0, 0, GaitTableModel::GaitIndexRole).toInt(), -1);
        QVERIFY(cell(0, GaitTableModel::MethodColumn).toString().startsWith(QStringLiteral("wave c=-3")));
        QVERIFY(!(model->flags(model->index(0, GaitTableModel::NameColumn)) & Qt::ItemIsEditable));
        QCOMPARE(cell(1, GaitTableModel::NameColumn).toString(), QStringLiteral("wave"));
        QCOMPARE(cell(1, 0, GaitTableModel::GaitIndexRole).toInt(), 0);
        QCOMPARE(cell(1, GaitTableModel::KindColumn).toString(), QStringLiteral("sine"));
        // The score a run recorded is said in the method's tooltip, not
        // beside the simulated values (it may aggregate over scenarios).
        QVERIFY(cell(1, GaitTableModel::MethodColumn, Qt::ToolTipRole).toString().contains(QStringLiteral("Recorded fitness: 0.3522.")));
        QVERIFY(cell(2, GaitTableModel::MethodColumn, Qt::ToolTipRole).toString().contains(QStringLiteral("Recorded fitness: -0.1250.")));
        QVERIFY(cell(1, GaitTableModel::MethodColumn).toString().startsWith(QStringLiteral("wave c=-3")));
        QCOMPARE(cell(2, GaitTableModel::MethodColumn).toString(), QStringLiteral("pso, seed 7"));
        QCOMPARE(model->headerData(GaitTableModel::HealthyColumn, Qt::Horizontal).toString(), QStringLiteral("Healthy fitness"));

        // The snake4 gait: listed, greyed, italic, with an icon and a tooltip.
        QCOMPARE(cell(1, 0, GaitTableModel::FitsRole).toBool(), true);
        QCOMPARE(cell(2, 0, GaitTableModel::FitsRole).toBool(), true);
        QCOMPARE(cell(3, 0, GaitTableModel::FitsRole).toBool(), false);
        QVERIFY(cell(3, 0, Qt::ToolTipRole).toString().contains(QStringLiteral("another shape")));
        QVERIFY(cell(3, 0, Qt::ToolTipRole).toString().contains(QStringLiteral("snake4")));
        QVERIFY(!cell(1, 0, Qt::ForegroundRole).isValid());
        QCOMPARE(cell(3, 2, Qt::ForegroundRole).value<QBrush>().color(),
                 QApplication::palette().color(QPalette::Disabled, QPalette::Text));
        QVERIFY(cell(3, 1, Qt::FontRole).value<QFont>().italic());
        QVERIFY(!cell(3, 0, Qt::DecorationRole).value<QIcon>().isNull());
        QVERIFY(!cell(1, 0, Qt::DecorationRole).isValid());

        // Changing the shape changes which gaits fit.
        doc.setOrganism(robot("snake4"));
        QCOMPARE(cell(1, 0, GaitTableModel::FitsRole).toBool(), false);
        QCOMPARE(cell(3, 0, GaitTableModel::FitsRole).toBool(), true);
        // Added gaits appear.
        doc.addGait({QStringLiteral("new"), travellingWaveGait(robot("snake4"))});
        QCOMPARE(model->rowCount(), 5);
        QVERIFY(!cell(4, GaitTableModel::MethodColumn, Qt::ToolTipRole).toString().contains(QStringLiteral("Recorded")));
        // No valid robot: no wave to list.
        doc.setGrid({}, QString(), QString());
        QCOMPARE(model->rowCount(), 4);
        QCOMPARE(cell(0, GaitTableModel::NameColumn).toString(), QStringLiteral("wave"));
    }

    void selectingARowSetsTheCurrentGait()
    {
        StudioDocument doc;
        fill(doc);
        GaitTable table(&doc);
        table.resize(500, 300);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        QSignalSpy current(&doc, &StudioDocument::currentGaitChanged);

        table.selectRow(2);
        QCOMPARE(doc.currentGait(), 1);
        // A click works the same; gaits for another shape can be selected too.
        const QRect rect = table.visualRect(table.model()->index(3, 0));
        QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, rect.center());
        QCOMPARE(doc.currentGait(), 2);
        QVERIFY(!doc.gaitFits(2));
        QCOMPARE(current.count(), 2);
        // The wave's row chooses no gait: the view plays the wave.
        table.selectRow(0);
        QCOMPARE(doc.currentGait(), -1);
        QCOMPARE(doc.playedScene()->gait.name, QStringLiteral("Travelling wave (built in)"));
        QCOMPARE(doc.playedScene()->gait.gait.parameters, travellingWaveGait(*doc.organism()).parameters);

        // The document's choice shows in the table.
        doc.setCurrentGait(0);
        QCOMPARE(table.selectionModel()->currentIndex().row(), 1);
        QVERIFY(table.selectionModel()->isRowSelected(1));
        // ... also after the list changed.
        doc.addGait({QStringLiteral("more"), travellingWaveGait(*doc.organism())});
        QVERIFY(table.selectionModel()->isRowSelected(1));
        QCOMPARE(doc.currentGait(), 0);
    }

    // Renaming and deleting a gait are undo steps that put the list and the
    // current gait back exactly, and say what they did in either language.
    void renameAndDeleteAreUndoable()
    {
        StudioDocument doc;
        fill(doc);
        GaitTable table(&doc);
        table.resize(500, 300);
        table.show();
        QVERIFY(QTest::qWaitForWindowExposed(&table));
        QUndoStack *undo = doc.undoStack();
        GaitTableModel *model = table.gaitModel();

        QVERIFY(model->setData(model->index(2, GaitTableModel::NameColumn), QStringLiteral("fast crawl")));
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("fast crawl"));
        QVERIFY(!undo->isClean());
        QCOMPARE(undo->undoText(), QStringLiteral("Rename gait “pso #7” to “fast crawl”"));
        QVERIFY(!model->setData(model->index(2, GaitTableModel::NameColumn), QStringLiteral("  "))); // no empty names
        QVERIFY(!model->setData(model->index(0, GaitTableModel::NameColumn), QStringLiteral("x")));  // nor the wave's
        undo->undo();
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("pso #7"));
        undo->redo();

        // Delete the current gait: the next one takes its place; undo restores both.
        table.selectRow(2);
        QCOMPARE(doc.currentGait(), 1);
        QVERIFY(table.deleteAction()->isEnabled());
        QTest::keyClick(&table, Qt::Key_Delete);
        QCOMPARE(doc.gaits().size(), std::size_t(2));
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("snake4 wave"));
        QCOMPARE(undo->undoText(), QStringLiteral("Delete gait “fast crawl”"));
        undo->undo();
        QCOMPARE(doc.gaits().size(), std::size_t(3));
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("fast crawl"));
        QCOMPARE(doc.currentGait(), 1);
        // The wave's row cannot be deleted.
        table.selectRow(0);
        QVERIFY(!table.deleteAction()->isEnabled());
        table.deleteSelectedGait();
        QCOMPARE(doc.gaits().size(), std::size_t(3));
        undo->setIndex(0);
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("pso #7"));
        QVERIFY(undo->isClean());
    }

    void parameterEditorRefusesOutOfBoundsAndAppliesAsNewGait()
    {
        StudioDocument doc;
        fill(doc);
        doc.setCurrentGait(0);
        ParameterEditor editor(&doc);
        QCOMPARE(editor.parameterCount(), 15);
        QTableWidget *table = editor.table();
        QCOMPARE(table->rowCount(), 15);
        QCOMPARE(table->item(0, ParameterEditor::NameColumn)->text(), QStringLiteral("f1 (Hz)"));
        QCOMPARE(table->item(1, ParameterEditor::NameColumn)->text(), QStringLiteral("A1 (rad)"));
        QCOMPARE(table->item(2, ParameterEditor::NameColumn)->text(), QStringLiteral("phi1 (rad)"));
        QCOMPARE(table->item(1, ParameterEditor::UpperColumn)->text().toDouble(), 0.628319);
        QCOMPARE(editor.spec(1).upper, std::numbers::pi / 5);
        const double a1 = doc.gaits()[0].gait.parameters[1];
        QCOMPARE(editor.value(1), a1);
        QVERIFY(!editor.isModified());

        // A1 ∈ [0, π/5]: 1.0 is refused, the cell keeps the old value and is marked.
        QSignalSpy refused(&editor, &ParameterEditor::valueRefused);
        table->item(1, ParameterEditor::ValueColumn)->setText(QStringLiteral("1.0"));
        QCOMPARE(refused.count(), 1);
        QCOMPARE(editor.value(1), a1);
        QVERIFY(std::fabs(table->item(1, ParameterEditor::ValueColumn)->text().toDouble() - a1) < 1e-5);
        QVERIFY(table->item(1, ParameterEditor::ValueColumn)->background().color() != QColor());
        QVERIFY(table->item(1, ParameterEditor::ValueColumn)->toolTip().contains(QStringLiteral("outside")));
        QVERIFY(!editor.isModified());
        // Not a number, and below the lower bound: refused as well.
        table->item(1, ParameterEditor::ValueColumn)->setText(QStringLiteral("abc"));
        table->item(0, ParameterEditor::ValueColumn)->setText(QStringLiteral("-0.1"));
        QCOMPARE(refused.count(), 3);
        QVERIFY(!editor.setValue(2, 7.0)); // phi ∈ [0, 2π]
        QCOMPARE(refused.count(), 4);

        // In bounds: accepted and marked as edited.
        table->item(1, ParameterEditor::ValueColumn)->setText(QStringLiteral("0.5"));
        QCOMPARE(refused.count(), 4);
        QCOMPARE(editor.value(1), 0.5);
        QVERIFY(editor.isModified());
        QVERIFY(table->item(1, ParameterEditor::ValueColumn)->font().bold());
        QVERIFY(editor.setValue(0, 0.15));

        // Apply as new gait: added, selected, the original untouched.
        QPushButton *apply = nullptr;
        for (QPushButton *b : editor.findChildren<QPushButton *>())
            if (b->text() == QStringLiteral("Apply as new gait"))
                apply = b;
        QVERIFY(apply);
        apply->click();
        QCOMPARE(doc.gaits().size(), std::size_t(4));
        const NamedGait &added = doc.gaits().back();
        QCOMPARE(added.name, QStringLiteral("wave (edited)"));
        QCOMPARE(added.gait.parameters[1], 0.5);
        QCOMPARE(added.gait.parameters[0], 0.15);
        QCOMPARE(added.gait.parameters[2], doc.gaits()[0].gait.parameters[2]);
        QVERIFY(!added.gait.fitness); // not scored for these parameters
        QCOMPARE(added.gait.organismHash, doc.gaits()[0].gait.organismHash);
        QVERIFY(QString::fromStdString(added.gait.provenance.settings).contains(QStringLiteral("A1=0.5")));
        QCOMPARE(doc.currentGait(), 3);
        QCOMPARE(doc.gaits()[0].gait.parameters[1], a1);
        // The editor now shows the new gait, unmodified.
        QCOMPARE(editor.value(1), 0.5);
        QVERIFY(!editor.isModified());
        // The addition is an undo step: undone, the list and the choice are as before.
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Add gait “wave (edited)”"));
        doc.undoStack()->undo();
        QCOMPARE(doc.gaits().size(), std::size_t(3));
        QCOMPARE(doc.currentGait(), 0);
        doc.undoStack()->redo();
        QCOMPARE(doc.gaits().size(), std::size_t(4));
        QCOMPARE(doc.currentGait(), 3);
        QCOMPARE(doc.gaits().back().gait.parameters[1], 0.5);

        // Edits survive a change to another gait; a different current gait reloads.
        QVERIFY(editor.setValue(1, 0.25));
        doc.addGait({QStringLiteral("other"), travellingWaveGait(*doc.organism())});
        QCOMPARE(editor.value(1), 0.25);
        // No gait chosen: the built-in wave, whose edits become a new gait too.
        doc.setCurrentGait(-1);
        QCOMPARE(editor.parameterCount(), 3 * doc.organism()->moduleCount());
        QCOMPARE(editor.value(1), travellingWaveGait(*doc.organism()).parameters[1]);
        QVERIFY(editor.setValue(1, 0.3));
        const int fromWave = editor.applyAsNewGait();
        QCOMPARE(doc.gaits()[std::size_t(fromWave)].name, QStringLiteral("Travelling wave (built in) (edited)"));
        QCOMPARE(doc.gaits()[std::size_t(fromWave)].gait.parameters[1], 0.3);
    }

    void amplitudeSpectrumFindsASine()
    {
        const double rate = 100, seconds = 50, amplitude = 0.7, frequency = 0.2;
        const std::vector<double> x = sine(amplitude, frequency, rate, seconds);
        std::vector<double> f;
        const std::vector<double> a = amplitudeSpectrum(x, rate, &f);
        QCOMPARE(a.size(), std::size_t(2501));
        QCOMPARE(f.size(), a.size());
        QCOMPARE(f[1], 0.02);
        QCOMPARE(f.back(), 50.0);
        const auto peak = static_cast<std::size_t>(std::max_element(a.begin(), a.end()) - a.begin());
        const double bin = rate / double(x.size());
        QVERIFY2(std::fabs(f[peak] - frequency) <= bin + 1e-12, qPrintable(QString::number(f[peak])));
        QVERIFY2(std::fabs(a[peak] - amplitude) <= 0.05 * amplitude, qPrintable(QString::number(a[peak])));
        // Far from the peak, next to nothing.
        QVERIFY(a[peak + 20] < 1e-3 * amplitude);

        // Between bins (0.21 Hz) the Hann window still keeps it within 16 %.
        const std::vector<double> off = amplitudeSpectrum(sine(amplitude, 0.21, rate, seconds), rate);
        QVERIFY(*std::max_element(off.begin(), off.end()) > 0.84 * amplitude);

        // Deterministic, also from several threads at once.
        std::vector<std::vector<double>> results(4);
        {
            std::vector<std::thread> threads;
            for (auto &r : results)
                threads.emplace_back([&r, &x, rate] { r = amplitudeSpectrum(x, rate); });
            for (auto &t : threads)
                t.join();
        }
        for (const auto &r : results)
            QVERIFY(r == a);

        // Degenerate input.
        QVERIFY(amplitudeSpectrum(std::vector<double>{1.0}, rate, &f).empty());
        QVERIFY(f.empty());
        QVERIFY(amplitudeSpectrum(x, 0).empty());
        // DC is not doubled.
        const std::vector<double> dc = amplitudeSpectrum(std::vector<double>(1000, 0.4), rate);
        QVERIFY(std::fabs(dc[0] - 0.4) < 1e-12);
    }

    void signalsPlotShowsARealTrajectory()
    {
        const Organism snake5 = robot("snake5");
        const Gait wave = travellingWaveGait(snake5);
        const Simulator simulator(snake5, wave.config);
        auto cpg = makeCpg(wave.kind, 5, wave.parameters);
        SimOptions options;
        options.duration = 10;
        options.record = true;
        const SimResult result = simulator.run(*cpg, options);
        QCOMPARE(result.trajectory.samples.size(), std::size_t(1000));

        SignalsPlot plot;
        plot.setTrajectory(result.trajectory, wave.config, QStringLiteral("wave"));
        QCOMPARE(plot.moduleCount(), 5);
        int withData = 0;
        for (int i = 0; i < plot.timePlot()->graphCount(); ++i)
            withData += plot.timePlot()->graph(i)->dataCount() > 0 ? 1 : 0;
        QCOMPARE(withData, 10); // one target and one actual per module
        for (int id = 1; id <= 5; ++id) {
            QCPGraph *target = plot.targetGraph(id);
            QCPGraph *actual = plot.actualGraph(id);
            QVERIFY(target && actual && target != actual);
            QCOMPARE(target->dataCount(), 1000);
            QCOMPARE(actual->dataCount(), 1000);
            // The module's hue; the target strong and solid, the actual lighter and dashed.
            QVERIFY(std::abs(target->pen().color().hsvHue() - moduleColor(id).hsvHue()) <= 2);
            QCOMPARE(actual->pen().color(), moduleColor(id));
            QVERIFY(actual->pen().color().lightness() > target->pen().color().lightness());
            QCOMPARE(target->pen().style(), Qt::SolidLine);
            QCOMPARE(actual->pen().style(), Qt::DashLine);
            // The recorded values, not a copy of the targets.
            const auto k = static_cast<std::size_t>(id - 1);
            QCOMPARE(target->data()->at(500)->value, result.trajectory.samples[500].targets[k]);
            QCOMPARE(actual->data()->at(500)->value, result.trajectory.samples[500].angles[k]);
            QCOMPARE(target->data()->at(500)->key, result.trajectory.samples[500].time);
            // Spectrum of the target peaks at the wave's 0.2 Hz (bins of 0.1 Hz).
            QCPGraph *spectrum = plot.spectrumGraph(id);
            QVERIFY(spectrum);
            double best = 0, at = 0;
            for (auto it = spectrum->data()->constBegin(); it != spectrum->data()->constEnd(); ++it)
                if (it->value > best) {
                    best = it->value;
                    at = it->key;
                }
            QVERIFY2(std::fabs(at - 0.2) <= 0.1 + 1e-9, qPrintable(QString::number(at)));
            QVERIFY(std::fabs(best - std::numbers::pi / 5) < 0.1 * std::numbers::pi / 5);
        }
        QVERIFY(!plot.targetGraph(6));
        // maxJointSpeed / (2π · π/5) = 3.2 / 3.948 ≈ 0.81 Hz.
        const double expected = wave.config.maxJointSpeed / (2 * std::numbers::pi * std::numbers::pi / 5);
        QVERIFY2(std::fabs(plot.followableFrequency() - expected) < 0.01 * expected,
                 qPrintable(QString::number(plot.followableFrequency())));
        QVERIFY(plot.spectrumPlot()->xAxis->range().contains(plot.followableFrequency()));

        // Another trajectory replaces the graphs instead of adding to them.
        plot.setTrajectory(result.trajectory, wave.config);
        QCOMPARE(plot.timePlot()->graphCount(), 12); // 10 + the two style keys
        plot.clear();
        QCOMPARE(plot.moduleCount(), 0);
        QCOMPARE(plot.timePlot()->graphCount(), 2);
    }

    void signalsPlotSimulatesTheDocumentInTheBackground()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        doc.setFailures(*FailureScenario::parse("3:stuck=0.5", 5));
        SignalsPlot plot(&doc);
        plot.resize(700, 600);
        QSignalSpy finished(&plot, &SignalsPlot::simulationFinished);
        // No gait: the travelling wave.
        QVERIFY(plot.simulate(doc, 5));
        QVERIFY(plot.isSimulating());
        QVERIFY(finished.wait(60000));
        QVERIFY(!plot.isSimulating());
        QCOMPARE(plot.moduleCount(), 5);
        QCOMPARE(plot.targetGraph(1)->dataCount(), 500);
        // The stuck hinge stays at its angle while its target swings.
        auto range = [](QCPGraph *g) {
            bool found = false;
            return g->data()->valueRange(found);
        };
        QVERIFY(range(plot.actualGraph(3)).size() < 0.05);
        QVERIFY(std::fabs(range(plot.actualGraph(3)).center() - 0.5) < 0.05);
        QVERIFY(range(plot.targetGraph(3)).size() > 1.0);

        // The current gait when it fits.
        fill(doc);
        doc.setCurrentGait(1);
        QVERIFY(plot.simulate(doc, 7)); // one period of 0.15 Hz
        QVERIFY(finished.wait(60000));
        QCOMPARE(plot.targetGraph(2)->dataCount(), 700);
        const double amplitude = range(plot.targetGraph(1)).size() / 2;
        QVERIFY(std::fabs(amplitude - 0.5) < 0.02); // pso #7 has A = 0.5

        if (const QByteArray dir = qgetenv("LOCO_GRAB_DIR"); !dir.isEmpty()) {
            doc.setFailures(*FailureScenario::parse("3:stuck=0.5", 5));
            doc.setCurrentGait(0);
            QVERIFY(plot.simulate(doc, 20));
            QVERIFY(finished.wait(60000));
            plot.show();
            QVERIFY(QTest::qWaitForWindowExposed(&plot));
            QVERIFY(plot.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/signals.png")));
        }

        // Destroying mid-run is clean and quick.
        QElapsedTimer timer;
        timer.start();
        {
            SignalsPlot busy(&doc);
            QVERIFY(busy.simulate(doc, 120));
            QTest::qWait(20);
        }
        QVERIFY2(timer.elapsed() < 5000, "destroying a running simulation took too long");
    }
};

QTEST_MAIN(TestGaitSignals)
#include "test_gaitsignals.moc"
