// SPDX-License-Identifier: GPL-3.0-or-later
// Project files: round trip, and bad files refused without touching the
// open project.
#include "document/projectfile.h"
#include "document/setrobotresultcommand.h"
#include "document/setsettingscommand.h"
#include "document/studiodocument.h"

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace loco;

namespace {

Organism robot(const char *name)
{
    return loadGridFile(std::string(LOCO_SOURCE_DIR "/robots/") + name + ".grid").organism;
}

void fill(StudioDocument &doc)
{
    doc.setOrganism(robot("snake5"));
    Gait wave = gaitFor(*doc.organism(), CpgKind::Sine, travellingWave(5, -3, 0.5, 0.2));
    wave.fitness = 0.25;
    wave.provenance.method = "wave";
    doc.addGait({QStringLiteral("wave"), wave});
    Gait other = gaitFor(robot("cross"), CpgKind::Sine, travellingWave(5, -2, 0.4, 0.1));
    doc.addGait({QStringLiteral("for the cross"), other});
    doc.setCurrentGait(0);
    doc.setFailures(*FailureScenario::parse("3:stuck=0.2,5:limp", 5));
    ProgressRecord r;
    r.iteration = 1;
    r.trueEvaluations = 20;
    r.bestFitness = 0.1;
    doc.addRun({QStringLiteral("pso #1"), QStringLiteral("method=pso seed=1"), {r}});
    OptimizerSettings settings;
    settings.request.method = "pso";
    settings.request.structuredStarts = false;
    settings.repeats = 3;
    doc.setSettings(settings);
}

} // namespace

class TestProject : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void roundTripsEverything()
    {
        StudioDocument doc;
        fill(doc);
        const QString path = m_dir.filePath(QStringLiteral("p.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));

        StudioDocument back;
        const auto error = ProjectFile::load(path, back);
        QVERIFY2(!error, error ? error->toString().c_str() : "");
        QVERIFY(back.cells() == doc.cells());
        QCOMPARE(back.name(), QStringLiteral("snake5"));
        QVERIFY(back.organism());
        QCOMPARE(back.organism()->contentHash(), doc.organism()->contentHash());
        QCOMPARE(back.gaits().size(), std::size_t(2));
        QCOMPARE(back.gaits()[0].gait.parameters, doc.gaits()[0].gait.parameters);
        QCOMPARE(*back.gaits()[0].gait.fitness, 0.25);
        QVERIFY(back.gaitFits(0));
        QVERIFY(!back.gaitFits(1)); // made for another shape, kept in the project
        QCOMPARE(back.currentGait(), 0);
        QCOMPARE(back.failures().toString(), doc.failures().toString());
        QCOMPARE(back.runs().size(), std::size_t(1));
        QCOMPARE(back.runs()[0].history[0].trueEvaluations, 20ll);
        QVERIFY(back.settings() == doc.settings());
        QCOMPARE(back.settings().repeats, 3);
        QVERIFY(back.undoStack()->isClean());
        QCOMPARE(ProjectFile::toJson(back), ProjectFile::toJson(doc));
    }

    // What the studio measured of each gait comes back with the project: the
    // simulated values as a cache that no edit made (opening and measuring
    // leave the project clean), the robot's result as an undo step.
    void keepsEachGaitsResults()
    {
        StudioDocument doc;
        fill(doc);
        const Gait &gait = doc.gaits()[0].gait;
        const QByteArray key = gaitKey(gait);
        QVERIFY(!doc.results(key));
        doc.setHealthyRun(key, {0.4125, -0.01, 0.125, 3.9, false});
        const std::vector<FailureScenario> scenarios{FailureScenario(), *FailureScenario::parse("2:stuck=0", 5)};
        doc.setScenarioFitness(key, {ScenarioFitness::Source::FailureMap, scenarios, {3.9, 1.0000000000000002}});
        QVERIFY(doc.undoStack()->isClean()); // a cache, not an edit
        QCOMPARE(doc.results(key)->tool, resultsTool());

        doc.undoStack()->push(new SetRobotResultCommand(&doc, gait, RobotResult{0.31}, [] { return QStringLiteral("r"); }));
        QVERIFY(!doc.undoStack()->isClean());
        QCOMPARE(doc.results(key)->robot->dx, 0.31);
        doc.undoStack()->undo();
        QVERIFY(!doc.results(key)->robot);
        doc.undoStack()->redo();
        // The wave that plays without a gait keeps its results too.
        const QByteArray waveKey = gaitKey(doc.builtInWave()->gait);
        doc.setHealthyRun(waveKey, {0.2, 0, 0, 2.0, false});

        const QString path = m_dir.filePath(QStringLiteral("results.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));
        StudioDocument back;
        const auto loadError = ProjectFile::load(path, back);
        QVERIFY2(!loadError, loadError ? loadError->toString().c_str() : "");
        QVERIFY(back.results(key));
        QVERIFY(*back.results(key) == *doc.results(key));
        QCOMPARE(back.results(key)->scenarios->fitness[1], 1.0000000000000002); // every digit
        QCOMPARE(back.results(waveKey)->healthy->fitness, 2.0);
        QCOMPARE(ProjectFile::toJson(back), ProjectFile::toJson(doc));

        // Another version's simulations are dropped (computed again), the
        // robot's measurement stays; another physics' wave takes nothing.
        QJsonObject root = QJsonDocument::fromJson(ProjectFile::toJson(doc)).object();
        QJsonArray gaits = root.value(QStringLiteral("gaits")).toArray();
        QJsonObject first = gaits.at(0).toObject();
        QJsonObject results = first.value(QStringLiteral("results")).toObject();
        results.insert(QStringLiteral("tool"), QStringLiteral("locostudio 0.0.1"));
        first.insert(QStringLiteral("results"), results);
        gaits.replace(0, first);
        root.insert(QStringLiteral("gaits"), gaits);
        QJsonObject settings = root.value(QStringLiteral("optimizer_settings")).toObject();
        QJsonObject sim = settings.value(QStringLiteral("sim")).toObject();
        sim.insert(QStringLiteral("friction"), 0.5);
        settings.insert(QStringLiteral("sim"), sim);
        root.insert(QStringLiteral("optimizer_settings"), settings);
        StudioDocument older;
        QVERIFY(!ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("older.locoproj"), older));
        QVERIFY(older.results(key));
        QVERIFY(!older.results(key)->healthy);
        QVERIFY(!older.results(key)->scenarios);
        QCOMPARE(older.results(key)->robot->dx, 0.31);
        QVERIFY(!older.results(gaitKey(older.builtInWave()->gait)));

        // A malformed result is refused, naming the gait and the member.
        results.insert(QStringLiteral("robot"), QJsonObject{{QStringLiteral("dx"), QStringLiteral("far")}});
        first.insert(QStringLiteral("results"), results);
        gaits.replace(0, first);
        root.insert(QStringLiteral("gaits"), gaits);
        const auto refused = ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("bad.locoproj"), older);
        QVERIFY(refused);
        QVERIFY2(refused->toString().find("gait 'wave': results.robot.dx") != std::string::npos, refused->toString().c_str());
    }

    void keepsADraft()
    {
        StudioDocument doc;
        GridCells cells;
        cells[{0, 0}] = {Direction::East, HingeKind::Pitch};
        cells[{0, 2}] = {Direction::North, HingeKind::Yaw}; // not docked: invalid
        doc.setGrid(cells, QStringLiteral("draft"), QString());
        QVERIFY(!doc.organism());
        const QString path = m_dir.filePath(QStringLiteral("d.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));
        StudioDocument back;
        QVERIFY(!ProjectFile::load(path, back));
        QVERIFY(back.cells() == cells);
        QVERIFY(!back.organism());
        QVERIFY(!back.validationErrors().empty());
    }

    void refusesNewerAndCorruptFilesKeepingTheOpenProject()
    {
        StudioDocument doc;
        fill(doc);
        const QByteArray before = ProjectFile::toJson(doc);

        QByteArray newer = before;
        newer.replace("\"version\": 1", "\"version\": 7");
        auto error = ProjectFile::fromJson(newer, QStringLiteral("new.locoproj"), doc);
        QVERIFY(error);
        QCOMPARE(QString::fromStdString(error->message),
                 QStringLiteral("written by a newer LocoStudio (project format 7); this version reads format 1 and older"));
        QCOMPARE(ProjectFile::toJson(doc), before);

        QByteArray corrupt = before;
        corrupt.insert(corrupt.indexOf("\"gaits\""), "}}}");
        error = ProjectFile::fromJson(corrupt, QStringLiteral("bad.locoproj"), doc);
        QVERIFY(error);
        QVERIFY(error->line > 1);
        QVERIFY(QString::fromStdString(error->message).startsWith(QStringLiteral("corrupt project")));
        QCOMPARE(ProjectFile::toJson(doc), before);

        // Settings a run would refuse are refused here too, naming the key.
        QByteArray badPhysics = before;
        const qsizetype friction = badPhysics.indexOf("\"friction\": 1", badPhysics.indexOf("\"optimizer_settings\""));
        QVERIFY(friction > 0);
        badPhysics.replace(friction, qsizetype(sizeof("\"friction\": 1") - 1), "\"friction\": -3");
        error = ProjectFile::fromJson(badPhysics, QStringLiteral("slippery.locoproj"), doc);
        QVERIFY(error);
        QCOMPARE(error->file, std::string("slippery.locoproj"));
        QVERIFY2(QString::fromStdString(error->message).startsWith(QStringLiteral("optimizer_settings: sim.friction")),
                 error->message.c_str());
        QCOMPARE(ProjectFile::toJson(doc), before);

        QByteArray badGait = before;
        badGait.replace("\"kind\": \"sine\"", "\"kind\": \"square\"");
        QVERIFY(ProjectFile::fromJson(badGait, QStringLiteral("g.locoproj"), doc));
        QCOMPARE(ProjectFile::toJson(doc), before);
    }

    void dirtyFlagFollowsTheUndoStack()
    {
        StudioDocument doc;
        QVERIFY(doc.undoStack()->isClean());
        doc.markModified();
        QVERIFY(!doc.undoStack()->isClean());
        const QString path = m_dir.filePath(QStringLiteral("c.locoproj"));
        fill(doc);
        QVERIFY(!ProjectFile::save(doc, path));
        doc.undoStack()->setClean();
        QVERIFY(doc.undoStack()->isClean());
    }

    // Training across physics ranges is document state: setting it is one
    // undo step, it is saved in the project and restored, and a project
    // whose ranges are broken is refused without touching the open one.
    void physicsRangesAreAnUndoStepAndSaved()
    {
        StudioDocument doc;
        fill(doc);
        doc.undoStack()->setClean();
        auto ranges = PhysicsRanges::parse(R"({"friction": [0.5, 1.2], "gain": [3, 6], "samples": 4})", "r.json");
        QVERIFY(ranges);
        OptimizerSettings next = doc.settings();
        next.request.simRanges = *ranges;
        doc.undoStack()->push(new SetSettingsCommand(&doc, next, QStringLiteral("sim_ranges"),
                                                     [] { return QStringLiteral("ranges"); }));
        QVERIFY(!doc.undoStack()->isClean());
        QVERIFY(doc.settings().request.simRanges == *ranges);
        doc.undoStack()->undo();
        QVERIFY(!doc.settings().request.simRanges);
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->redo();
        QCOMPARE(doc.settings().request.simRanges->samples, 4);

        const QString path = m_dir.filePath(QStringLiteral("ranges.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));
        StudioDocument back;
        const auto error = ProjectFile::load(path, back);
        QVERIFY2(!error, error ? error->toString().c_str() : "");
        QVERIFY(back.settings().request.simRanges == *ranges);
        QVERIFY(back.settings() == doc.settings());
        QCOMPARE(ProjectFile::toJson(back), ProjectFile::toJson(doc));

        QJsonObject root = QJsonDocument::fromJson(ProjectFile::toJson(doc)).object();
        QJsonObject settings = root.value(QStringLiteral("optimizer_settings")).toObject();
        settings.insert(QStringLiteral("sim_ranges"), QJsonObject{{QStringLiteral("friction"), QJsonArray{0.5, 20}}});
        root.insert(QStringLiteral("optimizer_settings"), settings);
        const QByteArray before = ProjectFile::toJson(back);
        const auto refused = ProjectFile::fromJson(QJsonDocument(root).toJson(), QStringLiteral("bad.locoproj"), back);
        QVERIFY(refused);
        QVERIFY2(refused->message.find("sim_ranges") != std::string::npos, refused->toString().c_str());
        QCOMPARE(ProjectFile::toJson(back), before);
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestProject)
#include "test_project.moc"
