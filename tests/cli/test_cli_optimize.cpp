// SPDX-License-Identifier: GPL-3.0-or-later
// loco optimize and loco failures through the real binary: reproducibility
// across thread counts, interruption and resume, bad checkpoints.
#include "clirunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QThread>

#include <csignal>

namespace loco {
namespace {

using namespace loco::clitest;

QJsonObject parseJson(const QString &text)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << text.toStdString();
    return doc.object();
}

QStringList optimizeArgs(const QStringList &extra)
{
    QStringList args{QStringLiteral("optimize"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--cpg"),
                     QStringLiteral("sine"), QStringLiteral("--method"), QStringLiteral("pso"), QStringLiteral("--seconds"),
                     QStringLiteral("3"), QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--json")};
    return args + extra;
}

int lineCount(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return 0;
    return static_cast<int>(file.readAll().count('\n'));
}

// Starts an optimization, stops it with `signal` once `after` iterations are
// done, and returns its exit code.
int interruptAfter(const QStringList &args, const QString &progress, int after, int signal)
{
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.start(QStringLiteral(LOCO_BIN), args);
    EXPECT_TRUE(process.waitForStarted(30000));
    for (int waited = 0; waited < 1200 && lineCount(progress) < after; ++waited)
        QThread::msleep(50);
    EXPECT_GE(lineCount(progress), after) << "the run made no progress";
    ::kill(static_cast<pid_t>(process.processId()), signal);
    EXPECT_TRUE(process.waitForFinished(60000));
    return process.exitStatus() == QProcess::CrashExit ? -signal : process.exitCode();
}

class CliOptimize : public ::testing::Test
{
protected:
    QString file(const char *name) const { return m_dir.filePath(QLatin1String(name)); }
    QTemporaryDir m_dir;
};

TEST_F(CliOptimize, SameResultOnOneAndTwoThreads)
{
    const Result one = loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("4"), QStringLiteral("--threads"),
                                          QStringLiteral("1")}));
    const Result two = loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("4"), QStringLiteral("--threads"),
                                          QStringLiteral("2"), QStringLiteral("--out"), file("best.json")}));
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();
    ASSERT_EQ(two.exitCode, 0) << two.err.toStdString();
    const QJsonObject a = parseJson(one.out), b = parseJson(two.out);
    EXPECT_EQ(a[QStringLiteral("best_parameters")], b[QStringLiteral("best_parameters")]);
    EXPECT_EQ(a[QStringLiteral("best_fitness")].toDouble(), b[QStringLiteral("best_fitness")].toDouble());
    EXPECT_EQ(a[QStringLiteral("true_evaluations")].toDouble(), 80.0);
    EXPECT_EQ(a[QStringLiteral("iterations")].toInt(), 4);

    // The best gait reproduces its fitness and records what made it.
    const Result check = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"),
                               file("best.json"), QStringLiteral("--json")});
    ASSERT_EQ(check.exitCode, 0) << check.err.toStdString();
    EXPECT_EQ(parseJson(check.out)[QStringLiteral("fitness")].toDouble(), b[QStringLiteral("best_fitness")].toDouble());
    QFile gait(file("best.json"));
    ASSERT_TRUE(gait.open(QIODevice::ReadOnly));
    const QJsonObject provenance = QJsonDocument::fromJson(gait.readAll()).object()[QStringLiteral("provenance")].toObject();
    EXPECT_EQ(provenance[QStringLiteral("method")].toString(), QStringLiteral("pso"));
    EXPECT_EQ(provenance[QStringLiteral("seed")].toString(), QStringLiteral("5"));
    EXPECT_TRUE(provenance[QStringLiteral("settings")].toString().contains(QStringLiteral("particles=20")));
}

TEST_F(CliOptimize, InterruptedAndKilledRunsResumeToTheSameResult)
{
    const QStringList budget{QStringLiteral("--iterations"), QStringLiteral("8")};
    const Result straight = loco(optimizeArgs(budget + QStringList{QStringLiteral("--history"), file("straight.csv")}));
    ASSERT_EQ(straight.exitCode, 0) << straight.err.toStdString();
    const QJsonObject reference = parseJson(straight.out);

    for (const int signal : {SIGINT, SIGKILL}) {
        const QString checkpoint = file(signal == SIGINT ? "int.ckpt" : "kill.ckpt");
        const QString progress = file(signal == SIGINT ? "int.jsonl" : "kill.jsonl");
        const int code = interruptAfter(optimizeArgs(budget + QStringList{QStringLiteral("--checkpoint"), checkpoint,
                                                                          QStringLiteral("--progress"), progress}),
                                        progress, 2, signal);
        EXPECT_EQ(code, signal == SIGINT ? 1 : -SIGKILL);
        const Result resumed = loco(optimizeArgs(budget + QStringList{QStringLiteral("--resume"), checkpoint,
                                                                      QStringLiteral("--history"), file("resumed.csv")}));
        ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
        const QJsonObject result = parseJson(resumed.out);
        EXPECT_EQ(result[QStringLiteral("best_parameters")], reference[QStringLiteral("best_parameters")]) << signal;
        EXPECT_EQ(result[QStringLiteral("best_fitness")].toDouble(), reference[QStringLiteral("best_fitness")].toDouble());
        EXPECT_EQ(result[QStringLiteral("true_evaluations")].toDouble(), 160.0);
        EXPECT_EQ(lineCount(file("resumed.csv")), 1 + 8); // the history covers the whole run
    }
}

TEST_F(CliOptimize, CorruptOrForeignCheckpointIsRefusedAndKept)
{
    const QByteArray garbage = "{ this is not a checkpoint";
    const QString corrupt = writeTemp(m_dir, QStringLiteral("bad.ckpt"), garbage);
    const Result run = loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("2"), QStringLiteral("--resume"), corrupt}));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.startsWith(corrupt + QStringLiteral(": corrupt checkpoint"))) << run.err.toStdString();
    QFile kept(corrupt);
    ASSERT_TRUE(kept.open(QIODevice::ReadOnly));
    EXPECT_EQ(kept.readAll(), garbage);

    const QString mine = file("mine.ckpt");
    ASSERT_EQ(loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("1"), QStringLiteral("--checkpoint"), mine})).exitCode, 0);
    QFile before(mine);
    ASSERT_TRUE(before.open(QIODevice::ReadOnly));
    const QByteArray saved = before.readAll();
    const Result other = loco({QStringLiteral("optimize"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--iterations"),
                               QStringLiteral("2"), QStringLiteral("--seconds"), QStringLiteral("3"), QStringLiteral("--seed"),
                               QStringLiteral("5"), QStringLiteral("--resume"), mine});
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_TRUE(other.err.contains(QStringLiteral("the checkpoint is for another problem"))) << other.err.toStdString();
    QFile after(mine);
    ASSERT_TRUE(after.open(QIODevice::ReadOnly));
    EXPECT_EQ(after.readAll(), saved);
}

TEST_F(CliOptimize, ProgressLinesAndUsageErrors)
{
    const Result run = loco(optimizeArgs({QStringLiteral("--evaluations"), QStringLiteral("50"), QStringLiteral("--progress"),
                                          file("p.jsonl"), QStringLiteral("--method"), QStringLiteral("fe-pso")}));
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    QFile progress(file("p.jsonl"));
    ASSERT_TRUE(progress.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = progress.readAll().trimmed().split('\n');
    ASSERT_GE(lines.size(), 3);
    const QJsonObject last = QJsonDocument::fromJson(lines.back()).object();
    for (const char *key : {"iteration", "true_evaluations", "estimated_evaluations", "best", "mean", "std",
                            "elapsed_seconds", "remaining_seconds"})
        EXPECT_TRUE(last.contains(QLatin1String(key))) << key;
    EXPECT_GE(last[QStringLiteral("true_evaluations")].toDouble(), 50.0);

    EXPECT_EQ(loco(optimizeArgs({QStringLiteral("--method"), QStringLiteral("annealing")})).exitCode, 2);
    EXPECT_EQ(loco(optimizeArgs({QStringLiteral("--failures"), QStringLiteral("all:9")})).exitCode, 2);
    EXPECT_EQ(loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("2"), QStringLiteral("--evaluations"),
                                 QStringLiteral("9")}))
                  .exitCode,
              2);
}

TEST_F(CliOptimize, EveryBadRequestFieldNamesItsOptionAndRange)
{
    writeTemp(m_dir, QStringLiteral("wind.json"), "{\"friction\": 0.3, \"wind\": 2}");
    writeTemp(m_dir, QStringLiteral("cut.json"), "{\"friction\": 0.3,");
    writeTemp(m_dir, QStringLiteral("slow.json"), "{\"gain\": 0}");
    struct Case
    {
        QStringList args;
        QString message;
    };
    const std::vector<Case> cases = {
        {{QStringLiteral("--friction"), QStringLiteral("-1")}, QStringLiteral("--friction must be in [0, 10]")},
        {{QStringLiteral("--torque"), QStringLiteral("0")}, QStringLiteral("--torque must be in (0, 10000] N·m")},
        {{QStringLiteral("--gain"), QStringLiteral("2000")}, QStringLiteral("--gain must be in (0, 1000] 1/s")},
        {{QStringLiteral("--dt"), QStringLiteral("0.5")}, QStringLiteral("--dt must be in (0, 0.1] s")},
        {{QStringLiteral("--friction"), QStringLiteral("slippery")}, QStringLiteral("--friction")},
        {{QStringLiteral("--solver"), QStringLiteral("fast")}, QStringLiteral("--solver must be step or quickstep, not \"fast\"")},
        {{QStringLiteral("--weights"), QStringLiteral("1")}, QStringLiteral("--weights must be A,B with both in [0, 1000]")},
        {{QStringLiteral("--weights"), QStringLiteral("1,-2")}, QStringLiteral("--weights must be A,B with both in [0, 1000]")},
        {{QStringLiteral("--vmax"), QStringLiteral("2")}, QStringLiteral("--vmax must be in (0, 1]")},
        {{QStringLiteral("--r-min"), QStringLiteral("1.5")}, QStringLiteral("--r-min must be in [0, 1]")},
        {{QStringLiteral("--seconds"), QStringLiteral("0")}, QStringLiteral("--seconds must be in (0, 600] s")},
        {{QStringLiteral("--minutes"), QStringLiteral("-3")}, QStringLiteral("--minutes must be positive")},
        {{QStringLiteral("--threads"), QStringLiteral("999")}, QStringLiteral("--threads must be 0 (all cores) .. 256")},
        {{QStringLiteral("--cpg"), QStringLiteral("cosine")},
         QStringLiteral("--cpg must be sine, nonlinear, fb-nonlinear or nonlinear-2s")},
        {{QStringLiteral("--failures"), QStringLiteral("random:9:2")}, QStringLiteral("--failures: Failure training \"random:9:2\"")},
        {{QStringLiteral("--sim-config"), file("wind.json")}, file("wind.json") + QStringLiteral(": \"wind\" is not a physics setting")},
        {{QStringLiteral("--sim-config"), file("cut.json")}, file("cut.json") + QStringLiteral(":1:18: malformed JSON")},
        {{QStringLiteral("--sim-config"), file("slow.json")}, file("slow.json") + QStringLiteral(": sim_config.gain must be in (0, 1000] 1/s")},
        {{QStringLiteral("--sim-config"), file("missing.json")}, file("missing.json") + QStringLiteral(": cannot open")},
        {{QStringLiteral("--sharing"), QStringLiteral("mirror")},
         QStringLiteral("--sharing robot \"snake4\" has no modules that mirror each other across its long axis")},
        {{QStringLiteral("--sharing"), QStringLiteral("halves")}, QStringLiteral("--sharing must be none or mirror")},
        {{QStringLiteral("--starts"), QStringLiteral("structured")},
         QStringLiteral("--starts structured applies to cmaes only; use random with pso")},
    };
    for (const Case &c : cases) {
        const Result run = loco(optimizeArgs(QStringList{QStringLiteral("--iterations"), QStringLiteral("1")} + c.args));
        EXPECT_EQ(run.exitCode, 2) << c.args.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(run.err.contains(c.message)) << run.err.toStdString() << " | wanted: " << c.message.toStdString();
        EXPECT_TRUE(run.out.isEmpty()) << run.out.toStdString();
    }
}

// The opt-in fast path is recorded like any physics setting: the gait says
// which solver found it, and simulating it uses that solver again.
TEST_F(CliOptimize, TheQuickStepSolverIsRecordedAndReplayed)
{
    const Result run = loco(optimizeArgs({QStringLiteral("--solver"), QStringLiteral("quickstep"), QStringLiteral("--iterations"),
                                          QStringLiteral("3"), QStringLiteral("--out"), file("fast.json")}));
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject result = parseJson(run.out);
    EXPECT_EQ(result[QStringLiteral("request")].toObject()[QStringLiteral("sim")].toObject()[QStringLiteral("solver")].toString(),
              QStringLiteral("quickstep"));
    const Result again = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"),
                               file("fast.json"), QStringLiteral("--seconds"), QStringLiteral("3"), QStringLiteral("--json")});
    ASSERT_EQ(again.exitCode, 0) << again.err.toStdString();
    const QJsonObject simulated = parseJson(again.out);
    EXPECT_EQ(simulated[QStringLiteral("sim_config")].toObject()[QStringLiteral("solver")].toString(), QStringLiteral("quickstep"));
    EXPECT_EQ(simulated[QStringLiteral("fitness")].toDouble(), result[QStringLiteral("best_fitness")].toDouble());
}

TEST_F(CliOptimize, PhysicsAndWeightsReachTheGaitAndACheckpointResumesWithThem)
{
    writeTemp(m_dir, QStringLiteral("light.json"), "{\"module_mass\": 0.8}");
    const QStringList physics{QStringLiteral("--friction"), QStringLiteral("0.6"), QStringLiteral("--torque"),
                              QStringLiteral("10"), QStringLiteral("--weights"), QStringLiteral("1,0.5"),
                              QStringLiteral("--sim-config"), file("light.json"), QStringLiteral("--iterations"),
                              QStringLiteral("6")};
    const Result straight = loco(optimizeArgs(physics + QStringList{QStringLiteral("--out"), file("best.json")}));
    ASSERT_EQ(straight.exitCode, 0) << straight.err.toStdString();
    const QJsonObject reference = parseJson(straight.out);
    const QJsonObject sim = reference[QStringLiteral("request")].toObject()[QStringLiteral("sim")].toObject();
    EXPECT_EQ(sim[QStringLiteral("friction")].toDouble(), 0.6);
    EXPECT_EQ(sim[QStringLiteral("torque_limit")].toDouble(), 10.0);
    EXPECT_EQ(sim[QStringLiteral("module_mass")].toDouble(), 0.8);

    // The gait records the physics and weights, and simulating it gives its fitness back.
    const Result check = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"),
                               file("best.json"), QStringLiteral("--seconds"), QStringLiteral("3"), QStringLiteral("--json")});
    ASSERT_EQ(check.exitCode, 0) << check.err.toStdString();
    const QJsonObject simulated = parseJson(check.out);
    EXPECT_EQ(simulated[QStringLiteral("fitness")].toDouble(), reference[QStringLiteral("best_fitness")].toDouble());
    EXPECT_EQ(simulated[QStringLiteral("sim_config")].toObject()[QStringLiteral("friction")].toDouble(), 0.6);
    EXPECT_EQ(simulated[QStringLiteral("weights")].toObject()[QStringLiteral("b")].toDouble(), 0.5);
    // The same gait under the default physics moves differently.
    const Result defaults = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"),
                                  file("best.json"), QStringLiteral("--seconds"), QStringLiteral("3"), QStringLiteral("--friction"),
                                  QStringLiteral("1"), QStringLiteral("--torque"), QStringLiteral("16"), QStringLiteral("--json")});
    ASSERT_EQ(defaults.exitCode, 0) << defaults.err.toStdString();
    EXPECT_NE(parseJson(defaults.out)[QStringLiteral("dx")].toDouble(), simulated[QStringLiteral("dx")].toDouble());

    // Stopped after 2 iterations and resumed with the same options: the uninterrupted result.
    const QString checkpoint = file("physics.ckpt");
    const QString progress = file("physics.jsonl");
    EXPECT_EQ(interruptAfter(optimizeArgs(physics + QStringList{QStringLiteral("--checkpoint"), checkpoint,
                                                                QStringLiteral("--progress"), progress}),
                             progress, 2, SIGINT),
              1);
    const Result resumed = loco(optimizeArgs(physics + QStringList{QStringLiteral("--resume"), checkpoint}));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    const QJsonObject result = parseJson(resumed.out);
    EXPECT_EQ(result[QStringLiteral("best_parameters")], reference[QStringLiteral("best_parameters")]);
    EXPECT_EQ(result[QStringLiteral("best_fitness")].toDouble(), reference[QStringLiteral("best_fitness")].toDouble());
    // Resuming it with other physics is refused, naming what differs.
    const Result other = loco(optimizeArgs({QStringLiteral("--iterations"), QStringLiteral("6"), QStringLiteral("--resume"),
                                            checkpoint}));
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_TRUE(other.err.contains(QStringLiteral("another problem"))) << other.err.toStdString();
}

TEST_F(CliOptimize, AWallClockBudgetStopsAndRecordsItsIterations)
{
    const Result run = loco(optimizeArgs({QStringLiteral("--minutes"), QStringLiteral("0.02"), QStringLiteral("--method"),
                                          QStringLiteral("cmaes")}));
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject result = parseJson(run.out);
    EXPECT_GE(result[QStringLiteral("iterations")].toInt(), 1);
    EXPECT_GE(result[QStringLiteral("elapsed_seconds")].toDouble(), 1.2);
    EXPECT_LT(result[QStringLiteral("elapsed_seconds")].toDouble(), 20.0);
    EXPECT_EQ(result[QStringLiteral("request")].toObject()[QStringLiteral("minutes")].toDouble(), 0.02);
    // The iterations it reached give the same result again as an iteration budget.
    const Result again = loco(optimizeArgs({QStringLiteral("--iterations"),
                                            QString::number(result[QStringLiteral("iterations")].toInt()),
                                            QStringLiteral("--method"), QStringLiteral("cmaes")}));
    ASSERT_EQ(again.exitCode, 0) << again.err.toStdString();
    EXPECT_EQ(parseJson(again.out)[QStringLiteral("best_parameters")], result[QStringLiteral("best_parameters")]);
}

TEST_F(CliOptimize, AGaitOfFormatOnePlaysWithANoteOnItsUnit)
{
    const Result wave = loco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake4.grid")});
    ASSERT_EQ(wave.exitCode, 0) << wave.err.toStdString();
    QJsonObject old = parseJson(wave.out);
    old.insert(QStringLiteral("version"), 1);
    old.remove(QStringLiteral("fitness_unit"));
    old.insert(QStringLiteral("fitness"), 0.1982); // as format 1 scored it, in metres
    const QString path = writeTemp(m_dir, QStringLiteral("old.json"), QJsonDocument(old).toJson());
    const Result run = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake4.grid"), QStringLiteral("--gait"), path,
                             QStringLiteral("--json")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("note: ") + path + QStringLiteral(": a format 1 gait")))
        << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("counts distance in metres"))) << run.err.toStdString();
    // Scored again, in module lengths: ten times the old distance term.
    const QJsonObject now = parseJson(run.out);
    EXPECT_EQ(now[QStringLiteral("fitness_unit")].toString(), QStringLiteral("module-lengths"));
    EXPECT_NEAR(now[QStringLiteral("fitness")].toDouble(), 10 * now[QStringLiteral("dx")].toDouble(), 0.01);
}

TEST_F(CliOptimize, FailuresListsEveryScenarioHealthyFirst)
{
    const QString gait = file("wave.json");
    ASSERT_EQ(loco({QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--no-score"),
                    QStringLiteral("--out"), gait})
                  .exitCode,
              0);
    const Result run = loco({QStringLiteral("failures"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait,
                             QStringLiteral("--max-failed"), QStringLiteral("2"), QStringLiteral("--seconds"),
                             QStringLiteral("4"), QStringLiteral("--json")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonArray rows = parseJson(run.out)[QStringLiteral("scenarios")].toArray();
    ASSERT_EQ(rows.size(), 16); // 1 + 5 + 10
    EXPECT_TRUE(rows.at(0)[QStringLiteral("failed")].toArray().isEmpty());
    for (int i = 2; i < rows.size(); ++i)
        EXPECT_GE(rows.at(i - 1)[QStringLiteral("fitness")].toDouble(), rows.at(i)[QStringLiteral("fitness")].toDouble());
    const Result text = loco({QStringLiteral("failures"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"), gait,
                              QStringLiteral("--seconds"), QStringLiteral("2")});
    EXPECT_TRUE(text.out.contains(QStringLiteral("none (healthy)"))) << text.out.toStdString();
    EXPECT_EQ(lines(text.out).size(), 1 + 6);
}

} // namespace
} // namespace loco
