// SPDX-License-Identifier: GPL-3.0-or-later
// Organism dock ▸ Suggest shapes…: the dialog's settings are what the
// search runs with, a real search of two-module shapes on a tiny budget
// fills the gallery as shapes are scored (best first), the run is document
// state (undo removes it, a saved project keeps it, a bad one is refused
// naming it), a cancelled run continues, and a double-click opens a shape
// with its gait in a new studio window. Set LOCO_GRAB_DIR to also write a
// PNG of the dialog there.
#include "document/projectfile.h"
#include "document/shapedocument.h"
#include "document/studiodocument.h"
#include "languageswitcher.h"
#include "mainwindow.h"
#include "shapes/shapegallery.h"
#include "shapes/suggestshapesdialog.h"

#include <QApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <cmath>
#include <memory>

using namespace loco;

namespace {

constexpr Orientation kPitchEast{Direction::East, HingeKind::Pitch};
constexpr Orientation kYawNorth{Direction::North, HingeKind::Yaw};

// Two pitching modules in a row, 2 s evaluations: a search of two-module
// shapes on a few hundred evaluations takes seconds.
void twoModules(StudioDocument &doc, Orientation second = kPitchEast)
{
    GridCells cells;
    cells[{0, 0}] = kPitchEast;
    cells[{0, 1}] = second;
    doc.setGrid(cells, QStringLiteral("pair"), QString());
    OptimizerSettings settings = doc.settings();
    settings.request.seconds = 2.0;
    doc.setSettings(settings);
    doc.undoStack()->clear();
}

// Tiny budgets: first 16, final 64 true evaluations per shape, six new
// shapes a generation, 320 evaluations in all.
void tinySearch(SuggestShapesDialog &dialog, long long total = 320)
{
    dialog.setModules(2);
    dialog.setOrientations(OrientationSet::pitchOnly());
    dialog.setFailureScore(SuggestShapesDialog::FailureScore::None);
    dialog.setSeed(5);
    dialog.setEvaluationThreads(2);
    dialog.setBudgets({16, 64, 6, total});
}

bool waitForEnd(SuggestShapesDialog &dialog, QSignalSpy &finished, QSignalSpy &stopped)
{
    for (int i = 0; i < 3000 && finished.isEmpty() && stopped.isEmpty(); ++i)
        QTest::qWait(100);
    return !finished.isEmpty() || !stopped.isEmpty() || !dialog.isRunning();
}

QByteArray runJson(const ShapeRun &run)
{
    return QJsonDocument(shapeRunToJson(run)).toJson(QJsonDocument::Compact);
}

MainWindow *otherWindow(const MainWindow *than)
{
    for (QWidget *w : QApplication::topLevelWidgets())
        if (auto *window = qobject_cast<MainWindow *>(w); window && window != than)
            return window;
    return nullptr;
}

} // namespace

class TestSuggestShapes : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void init()
    {
        QVERIFY(m_dir.isValid());
        m_settings = std::make_unique<QSettings>(m_dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
        m_settings->clear();
    }
    void cleanup() { m_settings.reset(); }

    // Every field of the form reaches the search's settings; the rest
    // (physics, task, CPG, evaluation seconds) is the document's.
    void theFormsSettingsAreTheSearchs()
    {
        StudioDocument doc;
        twoModules(doc);
        SuggestShapesDialog dialog(&doc);
        ShapeSearchSettings s;
        QString why;
        QVERIFY2(dialog.settings(s, &why), qPrintable(why));
        QCOMPARE(s.modules, 2); // the robot's count, at least 2
        QCOMPARE(s.orientations, OrientationSet::all());
        QVERIFY(!s.start);
        QCOMPARE(s.failures, std::string("none"));
        QCOMPARE(s.minutes, 10.0);

        // Starting from the robot asks for shapes of its size; the first
        // parent has the candidates' count, so four modules are refused.
        dialog.setModules(4);
        dialog.setStartFromShape(true);
        QVERIFY2(dialog.settings(s, &why), qPrintable(why));
        QCOMPARE(s.modules, 2);
        QVERIFY(s.start && s.start->sameShape(*doc.organism()));
        dialog.setModules(4);
        dialog.setOrientations(OrientationSet::pitchOnly());
        QVERIFY(!dialog.settings(s, &why));
        QVERIFY2(why.contains(QStringLiteral("has 2 module")), qPrintable(why));
        dialog.setStartFromShape(false);
        dialog.setFailureScore(SuggestShapesDialog::FailureScore::Mean, 0.3);
        dialog.setMinutes(2.5);
        dialog.setSeed(77);
        QVERIFY2(dialog.settings(s, &why), qPrintable(why));
        QCOMPARE(s.modules, 4);
        QCOMPARE(s.minModules, 0);
        QCOMPARE(s.orientations, OrientationSet::pitchOnly());
        QVERIFY(!s.start);
        QCOMPARE(s.failures, std::string("single"));
        QVERIFY(!s.worstFailure);
        QCOMPARE(s.failureWeight, 0.3);
        QCOMPARE(s.minutes, 2.5);
        QCOMPARE(s.seed, std::uint64_t(77));
        QCOMPARE(s.seconds, 2.0);
        QCOMPARE(s.sim, doc.settings().request.sim);
        QCOMPARE(s.task, doc.settings().request.task);
        dialog.setFailureScore(SuggestShapesDialog::FailureScore::Worst, 0.8);
        QVERIFY(dialog.settings(s));
        QVERIFY(s.worstFailure);
        QCOMPARE(s.failureWeight, 0.8);
        // An evaluation limit replaces the time budget.
        dialog.setBudgets({16, 64, 6, 320});
        QVERIFY(dialog.settings(s));
        QCOMPARE(s.totalEvaluations, 320LL);
        QCOMPARE(s.minutes, 0.0);
        QCOMPARE(s.firstBudget, 16LL);
        QCOMPARE(s.finalBudget, 64LL);
        QCOMPARE(s.population, 6);

        // What cannot make a search is refused with a reason.
        QString error;
        OrientationSet none = OrientationSet::all();
        for (Orientation o : OrientationSet::all().orientations())
            none.allow(o, false);
        dialog.setOrientations(none);
        QVERIFY(!dialog.settings(s, &error));
        QVERIFY(error.contains(QStringLiteral("orientation")));
        dialog.setOrientations(OrientationSet::pitchOnly());
        dialog.setModules(2);
        dialog.setStartFromShape(true);
        twoModules(doc, kYawNorth); // the robot has a yaw module: not in a pitch-only search
        QVERIFY(!dialog.settings(s, &error));
        QVERIFY(error.contains(QStringLiteral("module 2")));
        dialog.setStartFromShape(false);
        QVERIFY(dialog.settings(s));
    }

    // The whole loop in the studio: the dock's button, a real search, the
    // gallery, the document, save and load, and a double-click.
    void aSearchFillsTheGalleryAndOpensAShapeInANewWindow()
    {
        LanguageSwitcher languages;
        MainWindow window(*m_settings, languages);
        StudioDocument &doc = *window.document();
        twoModules(doc);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.suggestShapesButton()->isVisible());
        QTest::mouseClick(window.suggestShapesButton(), Qt::LeftButton);
        SuggestShapesDialog *dialog = window.shapesDialog();
        QVERIFY(dialog->isVisible());
        tinySearch(*dialog);
        ShapeGallery *gallery = dialog->gallery();
        QSignalSpy inserted(gallery->model(), &QAbstractItemModel::rowsInserted);
        QSignalSpy finished(dialog, &SuggestShapesDialog::searchFinished);
        QSignalSpy stopped(dialog, &SuggestShapesDialog::searchStopped);
        QVERIFY(dialog->start());
        QCOMPARE(dialog->runButton()->text(), QStringLiteral("Cancel"));
        QVERIFY(waitForEnd(*dialog, finished, stopped));
        QCOMPARE(finished.count(), 1);
        QCOMPARE(dialog->runButton()->text(), QStringLiteral("Start"));

        // The run is in the document, made with the form's settings.
        QVERIFY(doc.shapeRun());
        const ShapeRun run = *doc.shapeRun();
        QVERIFY(run.complete);
        QCOMPARE(run.settings.modules, 2);
        QCOMPARE(run.settings.orientations, OrientationSet::pitchOnly());
        QCOMPARE(run.settings.seed, std::uint64_t(5));
        QCOMPARE(run.settings.totalEvaluations, 320LL);
        QVERIFY(run.shapes.size() >= 2);
        long long spent = 0; // a small search ends on its own before the limit, never far past it
        for (const ShapeResult &shape : run.shapes) {
            QCOMPARE(shape.organism.moduleCount(), 2);
            for (const Module &m : shape.organism.modules())
                QCOMPARE(m.orientation.kind, HingeKind::Pitch);
            QVERIFY(shape.evaluations >= 16);
            spent += shape.evaluations;
        }
        QVERIFY(spent > 0 && spent <= 320 + 64);

        // The gallery shows every shape, best first, with its Δx; it was
        // filled shape by shape while the search ran, not once at the end.
        QCOMPARE(gallery->count(), static_cast<int>(run.shapes.size()));
        QVERIFY(inserted.count() > gallery->count());
        const std::vector<const ShapeResult *> ranked = run.ranking();
        for (int i = 0; i < gallery->count(); ++i)
            QCOMPARE(gallery->item(i)->data(ShapeGallery::KeyRole).toString(), QString::fromStdString(ranked[i]->key));
        for (int i = 1; i < static_cast<int>(ranked.size()); ++i)
            QVERIFY(ranked[i - 1]->score >= ranked[i]->score);
        QVERIFY(gallery->item(0)->text().startsWith(QStringLiteral("1. ") + QString::fromStdString(ranked[0]->organism.name())));
        QVERIFY(gallery->item(0)->text().contains(QStringLiteral("Δx %1 m").arg(std::abs(ranked[0]->healthyDx) < 0.0005 ? 0.0 : ranked[0]->healthyDx, 0, 'f', 3)));
        QVERIFY(!gallery->item(0)->icon().isNull());
        if (const QString dir = qEnvironmentVariable("LOCO_GRAB_DIR"); !dir.isEmpty())
            QVERIFY(dialog->grab().save(QDir(dir).filePath(QStringLiteral("shapes-dialog.png"))));

        // One undo step: undo takes the run and the gallery away, redo gives both back.
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("Suggest shapes")));
        QVERIFY(!doc.undoStack()->isClean());
        doc.undoStack()->undo();
        QVERIFY(!doc.shapeRun());
        QCOMPARE(gallery->count(), 0);
        doc.undoStack()->redo();
        QVERIFY(doc.shapeRun());
        QCOMPARE(gallery->count(), static_cast<int>(run.shapes.size()));

        // Saved and loaded, the run is the same, to the last bit.
        const QString path = m_dir.filePath(QStringLiteral("shapes.locoproj"));
        QVERIFY(window.saveProjectAs(path));
        StudioDocument loaded;
        QVERIFY(!ProjectFile::load(path, loaded));
        QVERIFY(loaded.shapeRun());
        QCOMPARE(runJson(*loaded.shapeRun()), runJson(run));
        for (std::size_t i = 0; i < run.shapes.size(); ++i) {
            QCOMPARE(loaded.shapeRun()->shapes[i].gait.parameters, run.shapes[i].gait.parameters);
            QVERIFY(loaded.shapeRun()->shapes[i].organism.sameShape(run.shapes[i].organism));
            QCOMPARE(loaded.shapeRun()->shapes[i].score, run.shapes[i].score);
        }
        SuggestShapesDialog reopened(&loaded);
        QCOMPARE(reopened.gallery()->count(), gallery->count());

        // Double-click on the best shape: a new window holds it with its
        // gait selected, as unsaved work; this project is untouched.
        const int stepsBefore = doc.undoStack()->count();
        QVERIFY(!otherWindow(&window));
        QListWidgetItem *best = gallery->item(0);
        gallery->scrollToItem(best);
        QTest::qWait(50); // the icon view lays its items out on the next event loop pass
        QVERIFY(gallery->viewport()->rect().contains(gallery->visualItemRect(best).center()));
        QSignalSpy activated(gallery, &ShapeGallery::shapeActivated);
        QSignalSpy asked(dialog, &SuggestShapesDialog::openShapeRequested);
        // QTest's double click on a widget is the second click alone: the first one goes before it.
        const QPoint centre = gallery->visualItemRect(best).center();
        QTest::mouseClick(gallery->viewport(), Qt::LeftButton, {}, centre);
        QCOMPARE(activated.count(), 0); // one click selects, it opens nothing
        QTest::mouseDClick(gallery->viewport(), Qt::LeftButton, {}, centre);
        QCOMPARE(activated.count(), 1);
        QCOMPARE(asked.count(), 1);
        MainWindow *opened = otherWindow(&window);
        QVERIFY(opened);
        std::unique_ptr<MainWindow> owned(opened); // closing would ask to save
        const StudioDocument &shapeDoc = *opened->document();
        QVERIFY(shapeDoc.organism());
        QVERIFY(shapeDoc.organism()->sameShape(ranked[0]->organism));
        QCOMPARE(shapeDoc.name(), QString::fromStdString(ranked[0]->organism.name()));
        QCOMPARE(shapeDoc.gaits().size(), std::size_t(1));
        QCOMPARE(shapeDoc.currentGait(), 0);
        QVERIFY(shapeDoc.gaitFits(0));
        QCOMPARE(shapeDoc.gaits()[0].gait.parameters, ranked[0]->gait.parameters);
        QCOMPARE(shapeDoc.settings().request.sim, run.settings.sim);
        QCOMPARE(shapeDoc.settings().request.seconds, run.settings.seconds);
        QVERIFY(!shapeDoc.shapeRun());
        QVERIFY(!shapeDoc.undoStack()->isClean());
        QVERIFY(opened->isWindowModified());
        QCOMPARE(doc.undoStack()->count(), stepsBefore);
        QVERIFY(opened->isVisible());
        QVERIFY(opened->pos() != window.pos()); // seen to open, not stacked exactly on this one
    }

    // Cancel keeps what was scored as an undo step; Continue goes on from
    // it to a complete run of the same settings.
    void aCancelledSearchIsKeptAndContinues()
    {
        StudioDocument doc;
        twoModules(doc);
        SuggestShapesDialog dialog(&doc);
        tinySearch(dialog, 600);
        QSignalSpy finished(&dialog, &SuggestShapesDialog::searchFinished);
        QSignalSpy stopped(&dialog, &SuggestShapesDialog::searchStopped);
        // Cancel as soon as the second shape is in the gallery.
        connect(dialog.gallery()->model(), &QAbstractItemModel::rowsInserted, &dialog, [&dialog] {
            if (dialog.gallery()->count() >= 2)
                dialog.cancel();
        });
        QVERIFY(dialog.start());
        QVERIFY(waitForEnd(dialog, finished, stopped));
        QCOMPARE(stopped.count(), 1);
        QVERIFY(doc.shapeRun());
        QVERIFY(!doc.shapeRun()->complete);
        const std::size_t kept = doc.shapeRun()->shapes.size();
        QVERIFY(kept >= 2);
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("cancelled")));
        QVERIFY(dialog.statusText().contains(QStringLiteral("Continue")));
        QCOMPARE(dialog.runButton()->text(), QStringLiteral("Continue"));

        disconnect(dialog.gallery()->model(), nullptr, &dialog, nullptr);
        stopped.clear();
        QVERIFY(dialog.start());
        QVERIFY(waitForEnd(dialog, finished, stopped));
        QCOMPARE(finished.count(), 1);
        QVERIFY(doc.shapeRun()->complete);
        QVERIFY(doc.shapeRun()->shapes.size() >= kept);
        // The kept shapes are the continued run's first ones.
        for (std::size_t i = 0; i < kept; ++i)
            QCOMPARE(doc.shapeRun()->shapes[i].order, static_cast<int>(i) + 1);
        QCOMPARE(doc.undoStack()->count(), 2);
    }

    // Projects without a run load as before; a bad run refuses the whole
    // project, naming the member, and leaves the open one as it was.
    void projectsWithoutARunLoadAndABadRunIsRefused()
    {
        StudioDocument doc;
        twoModules(doc);
        QJsonObject root = QJsonDocument::fromJson(ProjectFile::toJson(doc)).object();
        QVERIFY(!root.contains(QStringLiteral("shape_search")));
        StudioDocument loaded;
        QVERIFY(!ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("old.locoproj"), loaded));
        QVERIFY(!loaded.shapeRun());

        ShapeRun run;
        run.settings.modules = 2;
        ShapeResult shape;
        shape.key = "k";
        shape.organism = *doc.organism();
        shape.organism.setName("shape-1");
        shape.gait.moduleCount = 2;
        shape.gait.organismHash = doc.organism()->contentHash();
        shape.gait.parameters = {};
        run.shapes.push_back(shape);
        QJsonObject member = shapeRunToJson(run);
        QJsonArray shapes = member.value(QStringLiteral("shapes")).toArray();
        QJsonObject first = shapes.at(0).toObject();
        first.insert(QStringLiteral("grid"), QStringLiteral("name: broken\n>?>\n"));
        shapes.replace(0, first);
        member.insert(QStringLiteral("shapes"), shapes);
        root.insert(QStringLiteral("shape_search"), member);
        const auto error = ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("bad.locoproj"), loaded);
        QVERIFY(error);
        QVERIFY2(QString::fromStdString(error->message).startsWith(QStringLiteral("shape_search: shapes[0].grid")),
                 error->message.c_str());
        QVERIFY(!loaded.shapeRun());
        QVERIFY(loaded.organism());

        // A count no search takes is refused by name, not wrapped into an int.
        QJsonObject huge = shapeRunToJson(run);
        QJsonObject settings = huge.value(QStringLiteral("settings")).toObject();
        settings.insert(QStringLiteral("modules"), 1e12);
        huge.insert(QStringLiteral("settings"), settings);
        root.insert(QStringLiteral("shape_search"), huge);
        const auto tooMany = ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("huge.locoproj"), loaded);
        QVERIFY(tooMany);
        QVERIFY2(QString::fromStdString(tooMany->message).startsWith(QStringLiteral("shape_search: settings.modules")),
                 tooMany->message.c_str());
    }

private:
    QTemporaryDir m_dir;
    std::unique_ptr<QSettings> m_settings;
};

QTEST_MAIN(TestSuggestShapes)
#include "test_suggestshapes.moc"
