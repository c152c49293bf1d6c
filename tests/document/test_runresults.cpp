// SPDX-License-Identifier: GPL-3.0-or-later
// What a run leaves in the project: the objective its fitness measured
// survives the project file (and an older project's run says it has none),
// and a continued run's result takes the place of what its stop added, as
// one undo step.
#include "document/gaitcommands.h"
#include "document/projectfile.h"
#include "document/runobjective.h"
#include "document/studiodocument.h"
#include "document/updateruncommand.h"

#include "cpg/travellingwave.h"
#include "optim/optimizationrequest.h"
#include "organism/gridfile.h"

#include <QFile>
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

RunObjective objectiveOf(const Organism &organism, const std::string &failures,
                         FailureTraining::Aggregate aggregate = FailureTraining::Aggregate::Sum)
{
    OptimizationRequest r;
    r.failures = failures;
    r.aggregate = aggregate;
    const auto problem = r.problem(organism);
    if (!problem)
        qFatal("%s", qPrintable(problem.error().text()));
    return RunObjective::of(*problem);
}

ProgressRecord record(int iteration, double best)
{
    ProgressRecord r;
    r.iteration = iteration;
    r.trueEvaluations = 20LL * iteration;
    r.bestFitness = best;
    r.meanFitness = best / 2;
    return r;
}

NamedGait gaitNamed(const Organism &organism, const QString &name, double fitness)
{
    Gait g = gaitFor(organism, CpgKind::Sine, travellingWave(organism.moduleCount(), -3, 0.5, 0.2));
    g.fitness = fitness;
    return {name, g};
}

} // namespace

class TestRunResults : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void theObjectiveCountsTheScenariosEachCandidateIsScoredUnder()
    {
        const Organism snake5 = robot("snake5");
        const RunObjective healthy = objectiveOf(snake5, "none");
        QVERIFY(healthy.recorded);
        QVERIFY(!healthy.training);
        QCOMPARE(healthy.scenarios, 1);
        QCOMPARE(healthy.weights, FitnessWeights{});
        const RunObjective all = objectiveOf(snake5, "all:1");
        QVERIFY(all.training);
        QCOMPARE(all.scenarios, 6); // healthy and each of the 5 modules stuck
        QCOMPARE(objectiveOf(snake5, "worst:1:3").scenarios, 3);
        QVERIFY(!healthy.sameMeasure(all));
        QVERIFY(!all.sameMeasure(objectiveOf(snake5, "all:1", FailureTraining::Aggregate::Mean)));
        // Which scenarios does not change the scale: the same count and sum share an axis.
        QVERIFY(objectiveOf(snake5, "random:1:3").sameMeasure(objectiveOf(snake5, "worst:1:3")));
        QVERIFY(healthy.sameMeasure(objectiveOf(snake5, "none")));
        RunObjective otherWeights = healthy;
        otherWeights.weights.b = 0;
        QVERIFY(!healthy.sameMeasure(otherWeights));
        QVERIFY(RunObjective().sameMeasure(RunObjective())); // both "not recorded"
        QVERIFY(!RunObjective().sameMeasure(healthy));

        // A checkpoint's problem identity says the same, all:K counted with the robot at hand.
        OptimizationRequest r;
        r.failures = "all:1";
        const auto problem = r.problem(snake5);
        const QJsonObject identity = OptimizationRun::problemIdentity(*problem);
        QCOMPARE(RunObjective::fromProblemIdentity(identity, snake5.moduleCount()).scenarios, 6);
        QVERIFY(RunObjective::fromProblemIdentity(identity, snake5.moduleCount()).sameMeasure(all));
        const RunObjective unknownCount = RunObjective::fromProblemIdentity(identity);
        QVERIFY(unknownCount.recorded);
        QCOMPARE(unknownCount.scenarios, 0);
        QCOMPARE(unknownCount.failures, std::string("all:1"));
        QVERIFY(!RunObjective::fromProblemIdentity(QJsonObject()).recorded);
    }

    void theProjectKeepsWhatEachRunMeasured()
    {
        const Organism snake5 = robot("snake5");
        StudioDocument doc;
        doc.setOrganism(snake5);
        doc.addRun({QStringLiteral("healthy"), QStringLiteral("method=pso"), {record(1, 0.5)}, objectiveOf(snake5, "none")});
        doc.addRun({QStringLiteral("trained"), QStringLiteral("method=pso"), {record(1, 2.5)},
                    objectiveOf(snake5, "all:1", FailureTraining::Aggregate::Min)});
        const QString path = m_dir.filePath(QStringLiteral("runs.locoproj"));
        QVERIFY(!ProjectFile::save(doc, path));
        StudioDocument back;
        QVERIFY(!ProjectFile::load(path, back));
        QCOMPARE(back.runs().size(), std::size_t(2));
        QCOMPARE(back.runs()[0].objective, doc.runs()[0].objective);
        QCOMPARE(back.runs()[1].objective, doc.runs()[1].objective);
        QCOMPARE(back.runs()[1].objective.scenarios, 6);

        // A project written before runs kept their objective: "not recorded".
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(file.readAll()).object();
        file.close();
        QJsonArray runs = root.value(QStringLiteral("runs")).toArray();
        QJsonObject first = runs[0].toObject();
        QVERIFY(first.contains(QStringLiteral("objective")));
        first.remove(QStringLiteral("objective"));
        runs[0] = first;
        root.insert(QStringLiteral("runs"), runs);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(QJsonDocument(root).toJson());
        file.close();
        StudioDocument old;
        QVERIFY(!ProjectFile::load(path, old));
        QVERIFY(!old.runs()[0].objective.recorded);
        QVERIFY(old.runs()[1].objective.recorded);
    }

    void aContinuedRunReplacesWhatItsStopAdded()
    {
        const Organism snake5 = robot("snake5");
        StudioDocument doc;
        doc.setOrganism(snake5);
        doc.addGait(gaitNamed(snake5, QStringLiteral("mine"), 0.1));
        // The stop: the run's gait and record, one step.
        doc.undoStack()->push(new AddRunCommand(&doc, gaitNamed(snake5, QStringLiteral("pso sine #1"), 1.0),
                                                RunRecord{QStringLiteral("pso sine #1"), QString(), {record(1, 1.0)}},
                                                [] { return QStringLiteral("Add run"); }));
        doc.addGait(gaitNamed(snake5, QStringLiteral("later"), 0.2));
        doc.setCurrentGait(2);
        QCOMPARE(doc.gaits().size(), std::size_t(3));

        // The continued run ends: the same gait and record, updated in place.
        auto *update = new UpdateRunCommand(&doc, gaitNamed(snake5, QStringLiteral("pso sine #1"), 3.0),
                                            RunRecord{QStringLiteral("pso sine #1"), QString(),
                                                      {record(1, 1.0), record(2, 3.0)}},
                                            [] { return QStringLiteral("Update run"); });
        QCOMPARE(update->gaitIndex(), 1);
        doc.undoStack()->push(update);
        QCOMPARE(doc.gaits().size(), std::size_t(3));
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("pso sine #1"));
        QCOMPARE(*doc.gaits()[1].gait.fitness, 3.0);
        QCOMPARE(doc.currentGait(), 1);
        QCOMPARE(doc.runs().size(), std::size_t(1));
        QCOMPARE(doc.runs()[0].history.size(), std::size_t(2));

        doc.undoStack()->undo(); // what the stop had added, where it stood
        QCOMPARE(doc.gaits().size(), std::size_t(3));
        QCOMPARE(*doc.gaits()[1].gait.fitness, 1.0);
        QCOMPARE(doc.currentGait(), 2);
        QCOMPARE(doc.runs()[0].history.size(), std::size_t(1));
        doc.undoStack()->redo();
        QCOMPARE(*doc.gaits()[1].gait.fitness, 3.0);

        // Renamed since the stop: the continued run's gait is added again, not put over the renamed one.
        doc.renameGait(1, QStringLiteral("keep this"));
        doc.undoStack()->push(new UpdateRunCommand(&doc, gaitNamed(snake5, QStringLiteral("pso sine #1"), 4.0),
                                                   std::nullopt, [] { return QStringLiteral("Update run"); }));
        QCOMPARE(doc.gaits().size(), std::size_t(4));
        QCOMPARE(doc.gaits()[1].name, QStringLiteral("keep this"));
        QCOMPARE(doc.gaits()[3].name, QStringLiteral("pso sine #1"));
        QCOMPARE(doc.currentGait(), 3);
        doc.undoStack()->undo();
        QCOMPARE(doc.gaits().size(), std::size_t(3));
    }

private:
    QTemporaryDir m_dir;
};

QTEST_GUILESS_MAIN(TestRunResults)
#include "test_runresults.moc"
