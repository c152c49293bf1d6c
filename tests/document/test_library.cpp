// SPDX-License-Identifier: GPL-3.0-or-later
// The document's gait library and the robot's diagnosis as document state:
// setting a library and adopting a diagnosis are undo steps that own the
// dirty flag, undo brings back exactly what was there, and a library of
// another robot is kept but not used.
#include "document/projectfile.h"
#include "document/setfailurescommand.h"
#include "document/setlibrarycommand.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"

#include "organism/gridfile.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTest>

#ifdef QT_WIDGETS_LIB
#error "the document layer's tests must build without QtWidgets"
#endif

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

// A library as a build leaves it: the healthy entry and one per stuck module.
GaitLibrary libraryFor(const Organism &organism)
{
    GaitLibrary library;
    library.organismName = organism.name();
    library.organismHash = organism.contentHash();
    library.moduleCount = organism.moduleCount();
    Gait wave = travellingWaveGait(organism);
    wave.fitness = 1.5;
    library.entries.push_back({FailureScenario(), wave, 1.5, 1.25});
    for (int id = 1; id <= organism.moduleCount(); ++id) {
        FailureScenario s;
        s.set(id, {ModuleHealth::Stuck, 0});
        wave.fitness = 1.0 + 0.1 * id;
        library.entries.push_back({s, wave, 0.5, 0.75});
    }
    library.robust = wave;
    return library;
}

} // namespace

class TestLibrary : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void aLibraryIsOneUndoStep()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        doc.undoStack()->setClean();
        QSignalSpy changed(&doc, &StudioDocument::libraryChanged);
        QVERIFY(!doc.library());
        QVERIFY(!doc.libraryFits());

        const GaitLibrary library = libraryFor(*doc.organism());
        doc.undoStack()->push(new SetLibraryCommand(&doc, library, [] { return QStringLiteral("Build gait library"); }));
        QCOMPARE(changed.count(), 1);
        QVERIFY(doc.library());
        QCOMPARE(doc.library()->entries.size(), std::size_t(4));
        QVERIFY(doc.libraryFits());
        QVERIFY(!doc.undoStack()->isClean());
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Build gait library"));

        doc.undoStack()->undo();
        QVERIFY(!doc.library());
        QVERIFY(doc.undoStack()->isClean());
        QCOMPARE(changed.count(), 2);
        doc.undoStack()->redo();
        QCOMPARE(doc.library()->entries.size(), std::size_t(4));

        // A partial library replaced by the finished one: undo gives the partial one back.
        GaitLibrary more = library;
        more.entries.push_back({scenario("1:limp"), library.entries[1].gait, 0.2, 0.3});
        doc.undoStack()->push(new SetLibraryCommand(&doc, more, [] { return QStringLiteral("Finish gait library"); }));
        QCOMPARE(doc.library()->entries.size(), std::size_t(5));
        doc.undoStack()->undo();
        QCOMPARE(doc.library()->entries.size(), std::size_t(4));
        QVERIFY(!doc.library()->find(scenario("1:limp")));
        QVERIFY(doc.library()->find(scenario("2:stuck=0")));
    }

    // The library records the robot it was built for: another robot's is
    // kept in the project (the shape may come back) but does not fit.
    void aLibraryOfAnotherRobotDoesNotFit()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        doc.setLibrary(libraryFor(*doc.organism()));
        QVERIFY(doc.libraryFits());
        doc.setOrganism(robot("snake4"));
        QVERIFY(doc.library());
        QVERIFY(!doc.libraryFits());
        doc.setOrganism(robot("snake3"));
        QVERIFY(doc.libraryFits());
    }

    void replaceTakesTheLibraryOfTheNewDocument()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        doc.setLibrary(libraryFor(*doc.organism()));
        QSignalSpy changed(&doc, &StudioDocument::libraryChanged);
        doc.replace({});
        QVERIFY(!doc.library());
        QCOMPARE(changed.count(), 1);
    }

    // The library is saved with the project and comes back exactly
    // (through the library's own JSON), a partial one too.
    void theProjectKeepsItsLibrary()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        GaitLibrary library = libraryFor(*doc.organism());
        library.entries[2].robustFitness.reset(); // as a partial build leaves it
        library.provenance.seed = 7;
        doc.setLibrary(library);
        const QByteArray json = ProjectFile::toJson(doc);
        QVERIFY(QJsonDocument::fromJson(json).object().contains(QStringLiteral("gait_library")));

        StudioDocument loaded;
        QVERIFY(!ProjectFile::fromJson(json, QStringLiteral("p.locoproj"), loaded));
        QVERIFY(loaded.library());
        QVERIFY(loaded.libraryFits());
        QCOMPARE(QByteArray::fromStdString(gaitLibraryToJson(*loaded.library())),
                 QByteArray::fromStdString(gaitLibraryToJson(library)));
        QVERIFY(!loaded.library()->entries[2].robustFitness);
        QCOMPARE(*loaded.library()->entries[1].gait.fitness, 1.1);
        QVERIFY(loaded.undoStack()->isClean());

        // Without a library: no member, nothing loaded.
        StudioDocument none;
        none.setOrganism(robot("snake3"));
        QVERIFY(!QJsonDocument::fromJson(ProjectFile::toJson(none)).object().contains(QStringLiteral("gait_library")));
    }

    // A broken library refuses the whole project, naming the member, and
    // leaves the open document as it was.
    void aBadLibraryRefusesTheProject()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        doc.setLibrary(libraryFor(*doc.organism()));
        QJsonObject root = QJsonDocument::fromJson(ProjectFile::toJson(doc)).object();
        QJsonObject library = root.value(QStringLiteral("gait_library")).toObject();
        library.insert(QStringLiteral("entries"), QStringLiteral("none"));
        root.insert(QStringLiteral("gait_library"), library);

        StudioDocument open;
        open.setOrganism(robot("snake5"));
        const auto error = ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("bad.locoproj"), open);
        QVERIFY(error);
        QCOMPARE(error->file, std::string("bad.locoproj"));
        QVERIFY2(error->message.find("gait_library") != std::string::npos, error->message.c_str());
        QCOMPARE(open.organism()->moduleCount(), 5);
        QVERIFY(!open.library());
    }

    // "Use the robot's diagnosis": the document plays what the robot has,
    // the Undo menu says where it came from, undo gives the user's own
    // failures back.
    void adoptingTheDiagnosisIsAnUndoStepNamedAfterTheRobot()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        doc.setFailures(scenario("1:limp"));
        doc.undoStack()->setClean();
        QSignalSpy changed(&doc, &StudioDocument::failuresChanged);

        adoptRobotDiagnosis(doc, scenario("3:stuck=0.02,5:weak=0.4"));
        QCOMPARE(doc.failures(), scenario("3:stuck=0.02,5:weak=0.4"));
        QCOMPARE(changed.count(), 1);
        QVERIFY(!doc.undoStack()->isClean());
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("robot's diagnosis")));
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("3:stuck=0.02")));

        // The same again is no step.
        adoptRobotDiagnosis(doc, scenario("3:stuck=0.02,5:weak=0.4"));
        QCOMPARE(doc.undoStack()->count(), 1);

        doc.undoStack()->undo();
        QCOMPARE(doc.failures(), scenario("1:limp"));
        QVERIFY(doc.undoStack()->isClean());

        // A robot that finds nothing wrong: adopting it makes every module healthy.
        adoptRobotDiagnosis(doc, FailureScenario());
        QVERIFY(doc.failures().isHealthy());
        QVERIFY(doc.undoStack()->undoText().contains(QStringLiteral("healthy")));
    }
};

QTEST_GUILESS_MAIN(TestLibrary)
#include "test_library.moc"
