// SPDX-License-Identifier: GPL-3.0-or-later
// The Physics group's "Ranges…" row bound to a document: loading a ranges
// file, changing k and the aggregate are undo steps of the document's
// settings, a bad file changes nothing, and a saved project brings the
// ranges back into the form. With ranges set, the Gaits table's Δx tooltip
// gives each gait's mean and worst Δx over the physics they draw.
#include "document/projectfile.h"
#include "document/setsettingscommand.h"
#include "document/studiodocument.h"
#include "cpg/travellingwave.h"
#include "gaits/gaitmeasurer.h"
#include "gaits/gaittable.h"
#include "gaits/gaittablemodel.h"
#include "optim/evaluator.h"
#include "optim/rangespread.h"
#include "optimizer/optimizationform.h"
#include "optimizer/physicsrangesrow.h"
#include "optimizer/settingsbinding.h"
#include "organism/gridfile.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

using namespace loco;

class TestPhysicsRangesRow : public QObject
{
    Q_OBJECT

private:
    QString write(const char *name, const QByteArray &text)
    {
        const QString path = m_dir.filePath(QLatin1String(name));
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

private Q_SLOTS:
    void rangesAreDocumentStateWithUndo()
    {
        StudioDocument doc;
        doc.setOrganism(loadGridFile(LOCO_SOURCE_DIR "/robots/snake5.grid").organism);
        OptimizationForm form;
        SettingsBinding binding(&form);
        binding.setDocument(&doc);
        auto *row = form.findChild<PhysicsRangesRow *>();
        auto *samples = form.findChild<QSpinBox *>(QStringLiteral("rangesSamplesSpin"));
        auto *aggregate = form.findChild<QComboBox *>(QStringLiteral("rangesAggregateCombo"));
        auto *summary = form.findChild<QLabel *>(QStringLiteral("rangesSummary"));
        QVERIFY(row && samples && aggregate && summary);
        QVERIFY(!samples->isEnabled()); // nothing to draw without ranges
        QCOMPARE(summary->text(), QStringLiteral("none"));

        // A bad file is refused with its place, and nothing changes.
        const QString bad = write("bad.json", "{\n  \"friction\": [2, 1]\n}\n");
        const auto refused = row->loadFile(bad);
        QVERIFY(!refused);
        QCOMPARE(QString::fromStdString(refused.error().toString()).left(bad.size() + 5), bad + QStringLiteral(":2:3:"));
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(!doc.settings().request.simRanges);

        const QString good = write("r.json", R"({"friction": [0.5, 1.2], "module_mass": [0.9, 1.3], "samples": 4})");
        QVERIFY(row->loadFile(good));
        QVERIFY(doc.settings().request.simRanges);
        QCOMPARE(doc.settings().request.simRanges->samples, 4);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Change “Physics ranges”"));
        QCOMPARE(summary->text(), QStringLiteral("friction, module_mass"));
        QVERIFY(samples->isEnabled());
        QCOMPARE(samples->value(), 4);

        samples->setValue(6);
        aggregate->setCurrentIndex(aggregate->findData(QStringLiteral("worst")));
        QCOMPARE(doc.settings().request.simRanges->samples, 6);
        QCOMPARE(doc.settings().request.simRanges->aggregate, PhysicsRanges::Aggregate::Worst);
        QCOMPARE(doc.settings().request.simRanges->ranges.size(), std::size_t(2));

        // Saved and opened again: the form shows what the project holds.
        const QString project = m_dir.filePath(QStringLiteral("p.locoproj"));
        QVERIFY(!ProjectFile::save(doc, project));
        StudioDocument reopened;
        QVERIFY(!ProjectFile::load(project, reopened));
        OptimizationForm other;
        SettingsBinding otherBinding(&other);
        otherBinding.setDocument(&reopened);
        QCOMPARE(other.findChild<QSpinBox *>(QStringLiteral("rangesSamplesSpin"))->value(), 6);
        QVERIFY(reopened.settings().request.simRanges == doc.settings().request.simRanges);
        QVERIFY(other.values().request.simRanges == doc.settings().request.simRanges);

        // Loading, k and the aggregate are three steps; undone one by one.
        QCOMPARE(doc.undoStack()->count(), 3);
        doc.undoStack()->undo();
        QCOMPARE(doc.settings().request.simRanges->aggregate, PhysicsRanges::Aggregate::Mean);
        QCOMPARE(doc.settings().request.simRanges->samples, 6);
        doc.undoStack()->undo();
        QCOMPARE(doc.settings().request.simRanges->samples, 4);
        doc.undoStack()->undo();
        QVERIFY(!doc.settings().request.simRanges);
        QCOMPARE(summary->text(), QStringLiteral("none"));
        QVERIFY(!samples->isEnabled());
        doc.undoStack()->redo();
        QCOMPARE(doc.settings().request.simRanges->samples, 4);
        QCOMPARE(samples->value(), 4);

        row->clear();
        QVERIFY(!doc.settings().request.simRanges);
        doc.undoStack()->undo();
        QVERIFY(doc.settings().request.simRanges);
    }

    void theGaitTableShowsEachGaitsSpread()
    {
        const Organism snake3 = loadGridFile(LOCO_SOURCE_DIR "/robots/snake3.grid").organism;
        StudioDocument doc;
        doc.setOrganism(snake3);
        Gait gait = gaitFor(snake3, CpgKind::Sine, travellingWave(3, -2, 0.5, 0.15));
        gait.duration = 2.0;
        doc.addGait({QStringLiteral("wave"), gait});
        GaitTable table(&doc);
        {
            QSignalSpy idle(table.measurer(), &GaitMeasurer::idle);
            QVERIFY(idle.wait(60000));
        }
        const GaitTableModel *model = table.gaitModel();
        const int row = model->rowOfGait(0);
        const auto tip = [&] { return model->data(model->index(row, GaitTableModel::DxColumn), Qt::ToolTipRole).toString(); };
        QVERIFY(!tip().contains(QStringLiteral("physics drawn")));

        OptimizerSettings next = doc.settings();
        next.request.simRanges = *PhysicsRanges::parse(R"({"friction": [0.5, 1.2], "samples": 3})", "r.json");
        doc.undoStack()->push(new SetSettingsCommand(&doc, next, QStringLiteral("sim_ranges"), [] { return QString(); }));
        {
            QSignalSpy idle(table.measurer(), &GaitMeasurer::idle);
            QVERIFY(idle.wait(60000));
        }
        // The same numbers as core's spread over the same three physics.
        Evaluator evaluator(1);
        const RangeSpread expected = measureRangeSpread(snake3, gait.kind, gait.parameters,
                                                        {gait.task, gait.weights, gait.duration},
                                                        next.request.simRanges->draw(gait.config, next.request.seed),
                                                        FailureScenario(), evaluator);
        const QString text = tip();
        QVERIFY2(text.contains(QStringLiteral("Over the 3 physics drawn from the ranges")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("mean Δx %1 m").arg(expected.meanDx, 0, 'f', 3)), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("worst %1 m").arg(expected.worstDx, 0, 'f', 3)), qPrintable(text));
        QVERIFY(expected.worstDx < expected.meanDx);

        // Another seed draws other physics: the old spread is not shown as theirs.
        next.request.seed = 2;
        doc.undoStack()->push(new SetSettingsCommand(&doc, next, QStringLiteral("seed"), [] { return QString(); }));
        QVERIFY(!tip().contains(QStringLiteral("physics drawn")));
        {
            QSignalSpy idle(table.measurer(), &GaitMeasurer::idle);
            QVERIFY(idle.wait(60000));
        }
        QVERIFY(tip().contains(QStringLiteral("Over the 3 physics drawn")));
        doc.undoStack()->undo();
        doc.undoStack()->undo(); // no ranges: no spread
        QVERIFY(!tip().contains(QStringLiteral("physics drawn")));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_MAIN(TestPhysicsRangesRow)
#include "test_physicsrangesrow.moc"
