// SPDX-License-Identifier: GPL-3.0-or-later
// The document layer on its own: settings as undoable document state that
// projects keep exactly, the one played scene, replacing a document, a run
// as one undo step and the recovery copy's own file. This executable links
// loco_document and QtTest only: if the layer used QtWidgets it would not
// build.
#include "document/gaitcommands.h"
#include "document/projectfile.h"
#include "document/setcellscommand.h"
#include "document/setsettingscommand.h"
#include "document/studiodocument.h"
#include "document/wavegait.h"

#include "cpg/cpg.h"
#include "organism/gridfile.h"

#include <QSignalSpy>
#include <QTemporaryDir>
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

// An edit as the Optimizer dock makes it: the document's settings with one change.
void edit(StudioDocument &doc, const QString &field, const std::function<void(OptimizerSettings &)> &change)
{
    OptimizerSettings next = doc.settings();
    change(next);
    doc.undoStack()->push(new SetSettingsCommand(&doc, next, field, [field] { return QStringLiteral("Change ") + field; }));
}

// Settings with every member away from its default (three methods, since
// each has its own coefficients).
std::vector<OptimizerSettings> unusualSettings()
{
    OptimizerSettings ga;
    OptimizationRequest &r = ga.request;
    r.kind = CpgKind::FbNonlinear;
    r.method = "fe-ga";
    r.task = Task::RotateLeft;
    r.weights = {1.25, 0.75};
    r.sim.friction = 0.8;
    r.sim.torqueLimit = 9.5;
    r.sim.gain = 7.25;
    r.sim.dt = 0.005;
    r.sim.solver = StepSolver::QuickStep;
    r.sim.erp = 0.3;
    r.sim.cfm = 2e-5;
    r.iterations = 0;
    r.evaluations = 4321;
    r.seconds = 7.5;
    r.seed = 18446744073709551557ull; // past what a JSON number keeps
    r.threads = 3;
    r.rMin = 0.55;
    r.trueEvaluationFloor = 0.35;
    r.coefficients.population = 40;
    r.coefficients.mutationRate = 0.125;
    r.coefficients.keepFraction = 0.3;
    r.structuredStarts = false;
    r.failures = "random:2:5";
    r.aggregate = FailureTraining::Aggregate::Min;
    r.scenarios = std::vector<FailureScenario>{*FailureScenario::parse("1:stuck=0.25", 5),
                                               *FailureScenario::parse("2:limp,4:weak=0.5", 5)};
    r.scenarioSource = "scenarios.txt";
    ga.repeats = 7;
    ga.checkpointPath = QStringLiteral("/somewhere/run one.ckpt");

    OptimizerSettings pso;
    pso.request.method = "pso";
    pso.request.structuredStarts = false;
    pso.request.mirrorSharing = true;
    pso.request.minutes = 12.5;
    pso.request.iterations = 0;
    pso.request.vmax = 0.15;
    pso.request.coefficients.c1 = 1.5;
    pso.request.coefficients.c2 = 2.5;
    pso.request.coefficients.inertia = 0.7;
    pso.request.failures = "worst:1:2";
    pso.request.aggregate = FailureTraining::Aggregate::Mean;

    OptimizerSettings cmaes;
    cmaes.request.structuredStarts = true;
    cmaes.request.coefficients.sigma0 = 0.2;
    cmaes.request.coefficients.population = 12;
    cmaes.request.task = Task::Backward;
    return {ga, pso, cmaes};
}

} // namespace

class TestDocument : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    // Physics and optimizer settings are document state: an edit is an undo
    // step that marks the project modified, edits of one field in a row are
    // one step, and undo brings the old value back.
    void settingsEditsAreUndoStepsThatOwnTheDirtyFlag()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        doc.undoStack()->setClean();
        QSignalSpy changed(&doc, &StudioDocument::settingsChanged);
        QCOMPARE(doc.physics().friction, 1.0);

        // The arrows turned twice: one step.
        for (const double friction : {0.9, 0.8})
            edit(doc, QStringLiteral("sim.friction"), [friction](OptimizerSettings &s) { s.request.sim.friction = friction; });
        QCOMPARE(doc.physics().friction, 0.8);
        QCOMPARE(changed.count(), 2);
        QVERIFY(!doc.undoStack()->isClean());
        QCOMPARE(doc.undoStack()->count(), 1);
        // Another field is another step.
        edit(doc, QStringLiteral("seed"), [](OptimizerSettings &s) { s.request.seed = 4; });
        QCOMPARE(doc.undoStack()->count(), 2);
        doc.undoStack()->undo();
        QCOMPARE(doc.settings().request.seed, std::uint64_t(1));
        doc.undoStack()->undo();
        QCOMPARE(doc.physics().friction, 1.0);
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->redo();
        QCOMPARE(doc.physics().friction, 0.8);

        // Saved, then turned and turned back: nothing is left to save.
        doc.undoStack()->setClean();
        edit(doc, QStringLiteral("sim.gain"), [](OptimizerSettings &s) { s.request.sim.gain = 6; });
        QVERIFY(!doc.undoStack()->isClean());
        edit(doc, QStringLiteral("sim.gain"), [](OptimizerSettings &s) { s.request.sim.gain = SimConfig().gain; });
        QVERIFY(doc.undoStack()->isClean());
        QCOMPARE(doc.physics().friction, 0.8);
    }

    // Every setting the Optimizer dock shows comes back from the project
    // file exactly, the 64-bit seed and the scenarios' source too.
    void everyOptimizerSettingRoundTripsThroughTheProjectFile()
    {
        QTemporaryDir dir;
        int n = 0;
        for (const OptimizerSettings &settings : unusualSettings()) {
            const auto valid = settings.request.validate();
            QVERIFY2(valid, valid ? "" : qPrintable(valid.error().text()));
            StudioDocument doc;
            doc.setOrganism(robot("snake5"));
            doc.setSettings(settings);
            const QString path = dir.filePath(QStringLiteral("s%1.locoproj").arg(n++));
            QVERIFY(!ProjectFile::save(doc, path));
            StudioDocument back;
            const auto error = ProjectFile::load(path, back);
            QVERIFY2(!error, error ? error->toString().c_str() : "");
            QVERIFY(back.settings() == settings);
            QCOMPARE(back.settings().request.seed, settings.request.seed);
            QCOMPARE(back.settings().checkpointPath, settings.checkpointPath);
            QCOMPARE(back.settings().repeats, settings.repeats);
            QCOMPARE(ProjectFile::toJson(back), ProjectFile::toJson(doc));
        }
        // A project that never kept settings opens with the studio's defaults.
        QVERIFY(OptimizerSettings::fromJson({}) == OptimizerSettings());
        QString why;
        QVERIFY(!OptimizerSettings::fromJson({{QStringLiteral("repeats"), 0}}, &why));
        QCOMPARE(why, QStringLiteral("repeats must be a whole number 1..100"));
    }

    // One answer to "what is played, with what physics".
    void thePlayedSceneIsTheCurrentGaitOrTheWaveWithTheDocumentsPhysics()
    {
        StudioDocument doc;
        QVERIFY(!doc.playedScene());
        const Organism snake5 = robot("snake5");
        doc.setOrganism(snake5);
        OptimizerSettings settings;
        settings.request.sim.dt = 0.005;
        settings.request.sim.gain = 7.5;
        doc.setSettings(settings);

        // No gait chosen: the built-in wave, carrying the document's physics.
        auto scene = doc.playedScene();
        QVERIFY(scene && scene->builtInWave && !scene->refused);
        QCOMPARE(scene->gait.name, builtInWaveName());
        QCOMPARE(scene->gait.gait.parameters, travellingWaveGait(snake5).parameters);
        QVERIFY(scene->config == doc.physics());
        QVERIFY(scene->gait.gait.config == doc.physics());
        QCOMPARE(scene->duration, 10.0);

        // A stored gait plays with the physics it records.
        Gait own = travellingWaveGait(snake5);
        own.config.friction = 0.4;
        own.duration = 6;
        doc.setCurrentGait(doc.addGait({QStringLiteral("own"), own}));
        scene = doc.playedScene();
        QVERIFY(!scene->builtInWave);
        QCOMPARE(scene->gait.name, QStringLiteral("own"));
        QCOMPARE(scene->config.friction, 0.4);
        QCOMPARE(scene->config.dt, SimConfig().dt);
        QCOMPARE(scene->duration, 6.0);

        // A gait for another robot does not play; it stays what was chosen.
        doc.setCurrentGait(doc.addGait({QStringLiteral("cross"), travellingWaveGait(robot("cross"))}));
        scene = doc.playedScene();
        QVERIFY(scene->builtInWave);
        QVERIFY(scene->refused);
        QCOMPARE(scene->chosen().name, QStringLiteral("cross"));
        QCOMPARE(scene->config.dt, 0.005);

        // One rule: no hash, or the wrong parameter count, does not fit either.
        Gait noHash = own;
        noHash.organismHash.clear();
        Gait shortOne = own;
        shortOne.parameters.pop_back();
        for (const Gait &g : {noHash, shortOne}) {
            const int index = doc.addGait({QStringLiteral("odd"), g});
            doc.setCurrentGait(index);
            QVERIFY(!doc.gaitFits(index));
            QVERIFY(doc.playedScene()->refused);
        }
    }

    // A cell edit that renumbers modules (a module above the first makes
    // every number move on): the failures and the optimizer's training
    // scenarios follow their modules, a removed module's entries go, undo
    // brings all back, and views hear of the edit, its shift and the new
    // numbers in one go. A gait made for the old shape waits for it.
    void aCellEditCarriesWhatNamesModulesByNumber()
    {
        StudioDocument doc;
        const Organism snake3 = robot("snake3");
        doc.setOrganism(snake3);
        doc.setFailures(*FailureScenario::parse("3:limp", 3));
        OptimizerSettings settings = doc.settings();
        settings.request.scenarios = std::vector<FailureScenario>{FailureScenario(),
                                                                  *FailureScenario::parse("1:stuck,3:limp", 3)};
        doc.setSettings(settings);
        doc.setCurrentGait(doc.addGait({QStringLiteral("snake3 wave"), travellingWaveGait(snake3)}));
        QVERIFY(doc.gaitFits(0));

        QList<std::pair<QString, std::string>> heard; // signal, failures when it came
        QList<GridCell> shifts;
        connect(&doc, &StudioDocument::cellsEdited, this, [&](GridCell shift) {
            shifts << shift;
            heard << std::pair(QStringLiteral("cells"), doc.failures().toString());
        });
        for (auto [signal, name] : {std::pair(&StudioDocument::organismChanged, "organism"),
                                    std::pair(&StudioDocument::failuresChanged, "failures"),
                                    std::pair(&StudioDocument::settingsChanged, "settings")})
            connect(&doc, signal, this,
                    [&, name = QString::fromLatin1(name)] { heard << std::pair(name, doc.failures().toString()); });
        const auto scenarios = [&] {
            QStringList text;
            for (const FailureScenario &f : doc.settings().request.scenarios.value_or(std::vector<FailureScenario>{}))
                text << QString::fromStdString(f.toString());
            return text.join(QLatin1Char('|'));
        };

        const GridCells before = doc.cells();
        GridCells after;
        after[{0, 0}] = *orientationFromChar('^');
        for (const auto &[cell, orientation] : before)
            after[{cell.row + 1, cell.col}] = orientation;
        doc.undoStack()->push(new SetCellsCommand(&doc, before, after, QStringLiteral("Place module"), 0, QString(),
                                                  GridCell{1, 0}));
        QCOMPARE(doc.failures().toString(), std::string("4:limp"));
        QCOMPARE(scenarios(), QStringLiteral("|2:stuck=0,4:limp"));
        QCOMPARE(shifts, QList<GridCell>{GridCell({1, 0})});
        // The new numbers are in place when the first signal comes.
        const QList<std::pair<QString, std::string>> inOneGo{{QStringLiteral("cells"), "4:limp"},
                                                             {QStringLiteral("organism"), "4:limp"},
                                                             {QStringLiteral("failures"), "4:limp"},
                                                             {QStringLiteral("settings"), "4:limp"}};
        QCOMPARE(heard, inOneGo);
        // The gait names snake3 by its hash: it no longer fits and the wave plays.
        QVERIFY(!doc.gaitFits(0));
        QVERIFY(doc.playedScene()->builtInWave);
        QCOMPARE(doc.playedScene()->refused->name, QStringLiteral("snake3 wave"));

        heard.clear();
        doc.undoStack()->undo();
        QCOMPARE(doc.cells(), before);
        QCOMPARE(doc.failures().toString(), std::string("3:limp"));
        QCOMPARE(scenarios(), QStringLiteral("|1:stuck=0,3:limp"));
        QCOMPARE(shifts.last(), GridCell({-1, 0}));
        QCOMPARE(heard.first(), std::pair(QStringLiteral("cells"), std::string("3:limp")));
        QVERIFY(doc.gaitFits(0));
        QVERIFY(!doc.playedScene()->builtInWave);
        doc.undoStack()->redo();
        QCOMPARE(doc.failures().toString(), std::string("4:limp"));
        QCOMPARE(scenarios(), QStringLiteral("|2:stuck=0,4:limp"));

        // Removing the failed module removes its failure and its part of a scenario.
        GridCells shorter = doc.cells();
        shorter.erase(GridCell{1, 2});
        doc.undoStack()->push(new SetCellsCommand(&doc, doc.cells(), shorter, QStringLiteral("Remove module")));
        QVERIFY(doc.failures().isHealthy());
        QCOMPARE(scenarios(), QStringLiteral("|2:stuck=0"));
        doc.undoStack()->undo();
        QCOMPARE(doc.failures().toString(), std::string("4:limp"));

        // Loading is not an edit: no cellsEdited.
        const qsizetype edits = shifts.size();
        doc.setOrganism(robot("snake5"));
        QCOMPARE(shifts.size(), edits);
    }

    // Replacing the document: everything new, the undo stack empty and
    // clean, and documentReplaced comes after the new state is in place.
    void replaceSaysSoLastWithTheNewStateInPlace()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        doc.setCurrentGait(doc.addGait({QStringLiteral("g"), travellingWaveGait(robot("snake5"))}));
        edit(doc, QStringLiteral("seed"), [](OptimizerSettings &s) { s.request.seed = 9; });
        doc.addRun({QStringLiteral("r"), QString(), {}});
        QVERIFY(!doc.undoStack()->isClean());

        QStringList order;
        for (auto [signal, name] : {std::pair{&StudioDocument::organismChanged, "organism"},
                                    std::pair{&StudioDocument::gaitsChanged, "gaits"},
                                    std::pair{&StudioDocument::settingsChanged, "settings"},
                                    std::pair{&StudioDocument::runsChanged, "runs"},
                                    std::pair{&StudioDocument::documentReplaced, "replaced"}})
            connect(&doc, signal, this, [&order, name = QString::fromLatin1(name)] { order << name; });
        bool complete = false;
        connect(&doc, &StudioDocument::documentReplaced, this, [&] {
            complete = doc.name() == QStringLiteral("cross") && doc.gaits().empty() && doc.runs().empty()
                       && doc.currentGait() == -1 && doc.settings().request.seed == 1;
        });
        StudioDocument::Content content;
        const Organism cross = robot("cross");
        content.cells = StudioDocument::cellsOf(cross);
        content.name = QStringLiteral("cross");
        doc.replace(content);
        QCOMPARE(order.last(), QStringLiteral("replaced"));
        QVERIFY(order.contains(QStringLiteral("settings")) && order.contains(QStringLiteral("organism")));
        QVERIFY(complete);
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.undoStack()->isClean());
        QCOMPARE(doc.organism()->contentHash(), cross.contentHash());
    }

    // A finished run lands as one step: its gait (current) and its record.
    void aRunIsOneUndoStep()
    {
        StudioDocument doc;
        doc.setOrganism(robot("snake3"));
        doc.undoStack()->setClean();
        ProgressRecord record;
        record.iteration = 1;
        auto *command = new AddRunCommand(&doc, NamedGait{QStringLiteral("pso sine #1"), travellingWaveGait(*doc.organism())},
                                          RunRecord{QStringLiteral("pso sine #1"), QStringLiteral("method=pso"), {record}},
                                          [] { return QStringLiteral("Add run"); });
        QCOMPARE(command->gaitIndex(), 0);
        doc.undoStack()->push(command);
        QCOMPARE(doc.gaits().size(), std::size_t(1));
        QCOMPARE(doc.currentGait(), 0);
        QCOMPARE(doc.runs().size(), std::size_t(1));
        QVERIFY(!doc.undoStack()->isClean());
        doc.undoStack()->undo();
        QVERIFY(doc.gaits().empty());
        QVERIFY(doc.runs().empty());
        QCOMPARE(doc.currentGait(), -1);
        QVERIFY(doc.undoStack()->isClean());
        doc.undoStack()->redo();
        QCOMPARE(doc.runs().front().history.size(), std::size_t(1));
    }

    // A recovery copy names the file its work belongs to, and its robot.
    void aRecoveryCopyKnowsItsWorksFile()
    {
        QTemporaryDir dir;
        StudioDocument doc;
        doc.setOrganism(robot("snake5"));
        edit(doc, QStringLiteral("sim.friction"), [](OptimizerSettings &s) { s.request.sim.friction = 0.8; });
        const QString copy = dir.filePath(QStringLiteral("instance-1-0.locoproj"));
        const QString work = dir.filePath(QStringLiteral("T6b.locoproj"));
        QVERIFY(!ProjectFile::saveRecoveryCopy(doc, copy, work));
        const auto summary = ProjectFile::readRecoveryCopy(copy);
        QVERIFY(summary);
        QCOMPARE(summary->workFile, work);
        QCOMPARE(summary->robotName, QStringLiteral("snake5"));
        StudioDocument restored;
        QVERIFY(ProjectFile::readRecoveryCopy(copy, &restored));
        QCOMPARE(restored.physics().friction, 0.8);
        // An ordinary load reads the copy as a project.
        StudioDocument loaded;
        QVERIFY(!ProjectFile::load(copy, loaded));
        QCOMPARE(loaded.physics().friction, 0.8);
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "test_document.moc"
