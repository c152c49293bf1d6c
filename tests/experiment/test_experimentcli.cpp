// SPDX-License-Identifier: GPL-3.0-or-later
// loco experiment through the real binary: the study directory, progress,
// interruption and --resume, re-running one run alone, thread counts.
#include "studysupport.h"

#include <QJsonArray>
#include <QThread>

#include <csignal>

namespace loco {
namespace {

using namespace loco::studytest;

class Experiment : public ::testing::Test
{
protected:
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QString spec(const QByteArray &bytes, const QString &name = QStringLiteral("spec.json")) const
    {
        return writeFile(path(name), bytes);
    }
    // One uninterrupted study of smallSpec(), shared by the tests that compare with it.
    static const QString &reference()
    {
        static QTemporaryDir dir;
        static const QString study = [] {
            const QString s = writeFile(dir.filePath(QStringLiteral("spec.json")), smallSpec());
            const Result r = loco({QStringLiteral("experiment"), s, QStringLiteral("--out"), dir.filePath(QStringLiteral("study")),
                                   QStringLiteral("--threads"), QStringLiteral("2")});
            EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
            return dir.filePath(QStringLiteral("study"));
        }();
        return study;
    }
    QTemporaryDir m_dir;
};

TEST_F(Experiment, WritesTheStudyDirectory)
{
    const QString study = reference();
    const QJsonObject saved = readJson(study + QStringLiteral("/study.json"));
    EXPECT_EQ(saved.value(QStringLiteral("name")).toString(), QStringLiteral("small"));
    const QJsonObject provenance = saved.value(QStringLiteral("provenance")).toObject();
    EXPECT_EQ(provenance.value(QStringLiteral("tool")).toString(), QStringLiteral("loco"));
    EXPECT_EQ(provenance.value(QStringLiteral("spec_sha256")).toString().size(), 64);
    EXPECT_FALSE(provenance.value(QStringLiteral("started")).toString().isEmpty());

    const QStringList index = QString::fromUtf8(readAll(study + QStringLiteral("/runs.csv"))).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(index.size(), 1 + 2 * 2 * 2);
    EXPECT_TRUE(index.front().startsWith(QLatin1String("id,group,robot,robot_hash,cpg,method,r_min,vmax,failures")));
    const QStringList ids = runIds(study);
    ASSERT_EQ(ids.size(), 8);
    EXPECT_TRUE(ids.contains(QStringLiteral("snake4-sine-fe-pso-r_min=0.8-rep02"))) << ids.join(QLatin1Char(' ')).toStdString();

    const QString run = study + QStringLiteral("/runs/snake3-sine-fe-pso-r_min=0.8-rep01");
    const QJsonObject json = readJson(run + QStringLiteral("/run.json"));
    EXPECT_EQ(json.value(QStringLiteral("id")).toString(), QStringLiteral("snake3-sine-fe-pso-r_min=0.8-rep01"));
    EXPECT_EQ(json.value(QStringLiteral("group")).toString(), QStringLiteral("snake3-sine-fe-pso-r_min=0.8"));
    EXPECT_EQ(json.value(QStringLiteral("robot")).toString(), QStringLiteral("snake3"));
    EXPECT_EQ(json.value(QStringLiteral("robot_hash")).toString().size(), 64);
    EXPECT_EQ(json.value(QStringLiteral("settings")).toObject().value(QStringLiteral("r_min")).toDouble(), 0.8);
    EXPECT_EQ(json.value(QStringLiteral("settings")).toObject().value(QStringLiteral("failures")).toString(), QStringLiteral("none"));
    EXPECT_EQ(json.value(QStringLiteral("budget")).toObject().value(QStringLiteral("iterations")).toInt(), 3);
    EXPECT_EQ(json.value(QStringLiteral("iterations")).toInt(), 3);
    EXPECT_EQ(json.value(QStringLiteral("repeat")).toInt(), 1);
    EXPECT_GT(json.value(QStringLiteral("true_evaluations")).toInteger(), 0);
    EXPECT_TRUE(json.value(QStringLiteral("seed")).isDouble());
    const QStringList history = QString::fromUtf8(readAll(run + QStringLiteral("/history.csv"))).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(history.size(), 4);
    EXPECT_EQ(history.front(), QStringLiteral("iteration,true_evaluations,estimated_evaluations,best,mean,std,elapsed_seconds,remaining_seconds"));
    const QJsonObject best = readJson(run + QStringLiteral("/best.json"));
    EXPECT_EQ(best.value(QStringLiteral("fitness")).toDouble(), json.value(QStringLiteral("best_fitness")).toDouble());
    EXPECT_FALSE(QFile::exists(run + QStringLiteral("/failures.csv")));
}

TEST_F(Experiment, OneProgressLinePerRun)
{
    const Result r = loco({QStringLiteral("experiment"), spec(smallSpec(QStringLiteral("p"), 1)), QStringLiteral("--out"),
                           path(QStringLiteral("s"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList lines = r.err.split(QLatin1Char('\n'), Qt::SkipEmptyParts).filter(QStringLiteral("] "));
    ASSERT_EQ(lines.size(), 8) << r.err.toStdString();
    EXPECT_TRUE(lines.front().startsWith(QLatin1String("[1/8] snake3-sine-fe-pso-r_min=1-rep01  best ")));
    EXPECT_TRUE(lines.front().contains(QLatin1String(" evaluations ")));
    EXPECT_TRUE(lines.back().contains(QLatin1String("ETA 0:00")));
    EXPECT_TRUE(r.out.contains(QLatin1String("8 runs finished")));
}

TEST_F(Experiment, SameResultsOnOneAndTwoThreads)
{
    const Result r = loco({QStringLiteral("experiment"), spec(smallSpec()), QStringLiteral("--out"), path(QStringLiteral("one")),
                           QStringLiteral("--threads"), QStringLiteral("1")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    expectSameResults(reference(), path(QStringLiteral("one")));
}

// Stops a study with `signal` once its first run is on disk; its exit code.
int interruptAfterFirstRun(const QString &specPath, const QString &out, int signal)
{
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.setProcessEnvironment(testEnvironment());
    process.start(QStringLiteral(LOCO_BIN), {QStringLiteral("experiment"), specPath, QStringLiteral("--out"), out,
                                             QStringLiteral("--threads"), QStringLiteral("1")});
    EXPECT_TRUE(process.waitForStarted(30000));
    for (int waited = 0; waited < 6000; ++waited) {
        if (QFile::exists(out + QStringLiteral("/runs/snake3-sine-fe-pso-r_min=1-rep01/run.json")))
            break;
        QThread::msleep(10);
    }
    ::kill(static_cast<pid_t>(process.processId()), signal);
    EXPECT_TRUE(process.waitForFinished(60000));
    return process.exitStatus() == QProcess::CrashExit ? -signal : process.exitCode();
}

TEST_F(Experiment, ResumeAfterSigintGivesTheUninterruptedResults)
{
    const QString s = spec(smallSpec()), out = path(QStringLiteral("study"));
    EXPECT_EQ(interruptAfterFirstRun(s, out, SIGINT), 1);
    const int finished = runIds(out).size();
    EXPECT_GE(finished, 1);
    const Result resumed = loco({QStringLiteral("experiment"), s, QStringLiteral("--out"), out, QStringLiteral("--resume")});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    EXPECT_TRUE(resumed.err.contains(QStringLiteral("8 runs, ")));
    expectSameResults(reference(), out);
}

TEST_F(Experiment, ResumeAfterKillGivesTheUninterruptedResults)
{
    const QString s = spec(smallSpec()), out = path(QStringLiteral("study"));
    EXPECT_EQ(interruptAfterFirstRun(s, out, SIGKILL), -SIGKILL);
    const Result resumed = loco({QStringLiteral("experiment"), s, QStringLiteral("--out"), out, QStringLiteral("--resume"),
                                 QStringLiteral("--threads"), QStringLiteral("2")});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    expectSameResults(reference(), out);
    // Nothing left to do: --resume of a complete study runs nothing and succeeds.
    const Result again = loco({QStringLiteral("experiment"), s, QStringLiteral("--out"), out, QStringLiteral("--resume")});
    EXPECT_EQ(again.exitCode, 0) << again.err.toStdString();
    EXPECT_TRUE(again.err.contains(QStringLiteral("8 finished, 0 to run"))) << again.err.toStdString();
}

TEST_F(Experiment, RefusesAnotherSpecOnResumeAndAnExistingStudy)
{
    const QString out = path(QStringLiteral("study"));
    ASSERT_EQ(loco({QStringLiteral("experiment"), spec(smallSpec(QStringLiteral("a"), 1)), QStringLiteral("--out"), out}).exitCode, 0);
    const Result other = loco({QStringLiteral("experiment"), spec(smallSpec(QStringLiteral("a"), 2), QStringLiteral("b.json")),
                               QStringLiteral("--out"), out, QStringLiteral("--resume")});
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_TRUE(other.err.contains(QStringLiteral("the spec differs"))) << other.err.toStdString();
    EXPECT_TRUE(other.err.contains(QStringLiteral("budget"))) << other.err.toStdString();
    const Result again = loco({QStringLiteral("experiment"), path(QStringLiteral("spec.json")), QStringLiteral("--out"), out});
    EXPECT_EQ(again.exitCode, 2);
    EXPECT_TRUE(again.err.contains(QStringLiteral("already holds a study"))) << again.err.toStdString();
    const Result none = loco({QStringLiteral("experiment"), path(QStringLiteral("spec.json")), QStringLiteral("--out"),
                              path(QStringLiteral("empty")), QStringLiteral("--resume")});
    EXPECT_EQ(none.exitCode, 2);
}

TEST_F(Experiment, BadSpecIsLocated)
{
    const Result r = loco({QStringLiteral("experiment"), spec("{\n  \"name\": \"x\",\n  \"seeds\": 3\n}\n"),
                           QStringLiteral("--out"), path(QStringLiteral("s"))});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("spec.json:3:3: unknown key \"seeds\""))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(path(QStringLiteral("s/study.json"))));
}

// A run of a study, re-run alone with `loco optimize --seed`, gives the same gait.
TEST_F(Experiment, OneRunReRunAloneWithOptimize)
{
    const QString run = reference() + QStringLiteral("/runs/snake4-sine-fe-pso-r_min=0.8-rep02");
    const QJsonObject json = readJson(run + QStringLiteral("/run.json"));
    ASSERT_FALSE(json.isEmpty());
    const Result alone = loco({QStringLiteral("optimize"), kSourceDir + QStringLiteral("/robots/snake4.grid"),
                               QStringLiteral("--cpg"), QStringLiteral("sine"), QStringLiteral("--method"), QStringLiteral("fe-pso"),
                               QStringLiteral("--r-min"), QStringLiteral("0.8"), QStringLiteral("--iterations"), QStringLiteral("3"),
                               QStringLiteral("--seconds"), QStringLiteral("1"), QStringLiteral("--seed"),
                               QString::number(json.value(QStringLiteral("seed")).toInteger()), QStringLiteral("--json"),
                               QStringLiteral("--out"), path(QStringLiteral("alone.json"))});
    ASSERT_EQ(alone.exitCode, 0) << alone.err.toStdString();
    const QJsonObject summary = QJsonDocument::fromJson(alone.out.toUtf8()).object();
    EXPECT_EQ(summary.value(QStringLiteral("best_fitness")).toDouble(), json.value(QStringLiteral("best_fitness")).toDouble());
    EXPECT_EQ(summary.value(QStringLiteral("true_evaluations")).toDouble(),
              json.value(QStringLiteral("true_evaluations")).toDouble());
    EXPECT_EQ(readAll(path(QStringLiteral("alone.json"))), readAll(run + QStringLiteral("/best.json")));
}

// Physics and weights in a spec: fixed under "sim" and "weights", swept like r_min.
TEST_F(Experiment, ASpecSweepsFrictionAndEachRunIsOptimizeWithThatFriction)
{
    const QString file = spec(QStringLiteral(R"({
  "name": "friction",
  "kind": "sweep",
  "base_seed": 3,
  "robots": ["%1/robots/snake3.grid"],
  "cpgs": ["sine"],
  "methods": ["cmaes"],
  "budget": {"iterations": 2},
  "seconds": 1,
  "sim": {"torque_limit": 12},
  "weights": {"b": 1},
  "settings": {"sim.friction": [0.4, 1.2]},
  "baseline": {"sim.friction": 1.2}
}
)")
                                  .arg(kSourceDir)
                                  .toUtf8());
    const QString study = path(QStringLiteral("friction"));
    const Result r = loco({QStringLiteral("experiment"), file, QStringLiteral("--out"), study});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList ids = runIds(study);
    ASSERT_EQ(ids.size(), 2) << ids.join(QLatin1Char(' ')).toStdString();
    std::vector<double> fitness;
    for (const QString &id : ids) {
        const QJsonObject json = readJson(study + QStringLiteral("/runs/") + id + QStringLiteral("/run.json"));
        const QJsonObject request = json.value(QStringLiteral("request")).toObject();
        const double friction = json.value(QStringLiteral("swept")).toObject().value(QStringLiteral("sim.friction")).toDouble();
        EXPECT_EQ(request.value(QStringLiteral("sim")).toObject().value(QStringLiteral("friction")).toDouble(), friction) << id.toStdString();
        EXPECT_EQ(request.value(QStringLiteral("sim")).toObject().value(QStringLiteral("torque_limit")).toDouble(), 12.0);
        EXPECT_EQ(request.value(QStringLiteral("weights")).toObject().value(QStringLiteral("b")).toDouble(), 1.0);
        EXPECT_EQ(json.value(QStringLiteral("settings")).toObject().value(QStringLiteral("sim.friction")).toDouble(), friction);
        fitness.push_back(json.value(QStringLiteral("best_fitness")).toDouble());
        // The run alone, through loco optimize with the same physics: the same gait.
        const Result alone = loco({QStringLiteral("optimize"), kSourceDir + QStringLiteral("/robots/snake3.grid"),
                                   QStringLiteral("--method"), QStringLiteral("cmaes"), QStringLiteral("--iterations"),
                                   QStringLiteral("2"), QStringLiteral("--seconds"), QStringLiteral("1"), QStringLiteral("--seed"),
                                   QString::number(json.value(QStringLiteral("seed")).toInteger()), QStringLiteral("--friction"),
                                   QString::number(friction), QStringLiteral("--torque"), QStringLiteral("12"),
                                   QStringLiteral("--weights"), QStringLiteral("1,1"), QStringLiteral("--starts"),
                                   QStringLiteral("random"), QStringLiteral("--out"),
                                   path(id + QStringLiteral(".json"))});
        ASSERT_EQ(alone.exitCode, 0) << alone.err.toStdString();
        EXPECT_EQ(readAll(path(id + QStringLiteral(".json"))),
                  readAll(study + QStringLiteral("/runs/") + id + QStringLiteral("/best.json")));
    }
    EXPECT_NE(fitness[0], fitness[1]);
    // The report treats the friction as the swept setting.
    const Result report = loco({QStringLiteral("report"), study});
    ASSERT_EQ(report.exitCode, 0) << report.err.toStdString();
    EXPECT_TRUE(readAll(study + QStringLiteral("/report.html")).contains("sim.friction"));

    // A bad physics value in a spec is located.
    const QString bad = spec(QStringLiteral(R"({"name": "x", "kind": "sweep", "robots": ["snake3"], "cpgs": ["sine"],
  "methods": ["cmaes"], "budget": {"iterations": 1},
  "settings": {"sim.friction": [0.4, -1]}}
)")
                                 .toUtf8(),
                             QStringLiteral("bad.json"));
    const Result refused = loco({QStringLiteral("experiment"), bad, QStringLiteral("--out"), path(QStringLiteral("b"))});
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_TRUE(refused.err.contains(QStringLiteral("bad.json:3:16: sim.friction values must be in [0, 10]")))
        << refused.err.toStdString();
}

TEST_F(Experiment, FailureStudyScoresEveryScenario)
{
    const QByteArray s = QStringLiteral(R"({"name": "f", "kind": "failures", "robots": ["%1/robots/snake3.grid"],
        "cpgs": ["sine"], "methods": ["pso"], "budget": {"iterations": 1}, "seconds": 1, "repeats": 1,
        "settings": {"failures": ["none", "random:2:2"]}})")
                             .arg(kSourceDir)
                             .toUtf8();
    const Result r = loco({QStringLiteral("experiment"), spec(s), QStringLiteral("--out"), path(QStringLiteral("f"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList rows = QString::fromUtf8(readAll(path(QStringLiteral("f/runs/snake3-sine-pso-failures=random_2_2-rep01/failures.csv"))))
                                 .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(rows.size(), 1 + 1 + 3 + 3); // header, healthy, C(3,1), C(3,2)
    EXPECT_EQ(rows[0], QStringLiteral("scenario,failed_count,failed_modules,fitness"));
    EXPECT_TRUE(rows[1].startsWith(QLatin1String("none,0,,"))) << rows[1].toStdString();
    EXPECT_EQ(rows[2].section(QLatin1Char(','), 1, 2), QStringLiteral("1,1")) << rows[2].toStdString();
    EXPECT_EQ(rows[5].section(QLatin1Char(','), 0, 2), QStringLiteral("1:stuck=0;2:stuck=0,2,1;2")) << rows[5].toStdString();
    EXPECT_EQ(rows[7].section(QLatin1Char(','), 1, 2), QStringLiteral("2,2;3")) << rows[7].toStdString();
    for (const QString &row : rows)
        EXPECT_EQ(row.count(QLatin1Char(',')), 3) << row.toStdString();
    EXPECT_EQ(readJson(path(QStringLiteral("f/runs/snake3-sine-pso-failures=random_2_2-rep01/run.json")))
                  .value(QStringLiteral("settings")).toObject().value(QStringLiteral("failures")).toString(),
              QStringLiteral("random:2:2"));
}

// The shipped quick variants of the thesis's experiments run to the end.
class QuickSpec : public ::testing::TestWithParam<const char *>
{
};

TEST_P(QuickSpec, Runs)
{
    QTemporaryDir dir;
    const QString specPath = kSourceDir + QStringLiteral("/experiments/quick/") + QLatin1String(GetParam()) + QStringLiteral(".json");
    const Result r = loco({QStringLiteral("experiment"), specPath, QStringLiteral("--out"), dir.filePath(QStringLiteral("s"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const int rows = QString::fromUtf8(readAll(dir.filePath(QStringLiteral("s/runs.csv")))).count(QLatin1Char('\n'));
    EXPECT_EQ(rows - 1, runIds(dir.filePath(QStringLiteral("s"))).size());
    EXPECT_GT(rows, 1);
}

INSTANTIATE_TEST_SUITE_P(Thesis, QuickSpec,
                         ::testing::Values("thesis-4.3.1-vmax", "thesis-4.3.1-rmin", "thesis-4.3.2-comparison",
                                           "thesis-4.3.3-failures-1", "thesis-4.3.3-failures-2", "comparison-cmaes-hybrid",
                                           "thesis-4.3.2-snake5-pso-fepso", "every-shape"),
                         [](const auto &info) {
                             std::string name = info.param;
                             for (char &c : name)
                                 if (c == '.' || c == '-')
                                     c = '_';
                             return name;
                         });

} // namespace
} // namespace loco
