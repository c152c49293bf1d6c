// Project files: round trip, and bad files refused without touching the
// open project.
#include "document/projectfile.h"
#include "document/studiodocument.h"

#include "cpg/travellingwave.h"
#include "organism/gridfile.h"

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

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestProject)
#include "test_project.moc"
