// SPDX-License-Identifier: GPL-3.0-or-later
// mpirun -n 3 loco experiment: rank 0 schedules and writes, two workers run;
// the study equals a single-process run of the same spec. mpirun -n 3 loco
// optimize: every rank simulates a share of each batch; the optimization
// equals a single-process one.
#include "studysupport.h"

namespace loco {
namespace {

using namespace loco::studytest;

TEST(Mpi, SameResultsAsOneProcess)
{
    QTemporaryDir dir;
    const QString spec = writeFile(dir.filePath(QStringLiteral("spec.json")), smallSpec(QStringLiteral("mpi"), 2));
    const Result single = loco({QStringLiteral("experiment"), spec, QStringLiteral("--out"), dir.filePath(QStringLiteral("one"))});
    ASSERT_EQ(single.exitCode, 0) << single.err.toStdString();
    const Result mpi = runProgram(QStringLiteral(LOCO_MPIEXEC),
                                  {QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-n"),
                                   QStringLiteral("3"), QStringLiteral(LOCO_BIN), QStringLiteral("experiment"), spec,
                                   QStringLiteral("--out"), dir.filePath(QStringLiteral("mpi")), QStringLiteral("--threads"),
                                   QStringLiteral("1")});
    ASSERT_EQ(mpi.exitCode, 0) << mpi.err.toStdString() << mpi.out.toStdString();
    EXPECT_TRUE(mpi.err.contains(QStringLiteral("on 2 MPI worker ranks"))) << mpi.err.toStdString();
    EXPECT_EQ(mpi.err.count(QStringLiteral(" evaluations ")), 8) << mpi.err.toStdString();
    expectSameResults(dir.filePath(QStringLiteral("one")), dir.filePath(QStringLiteral("mpi")));
}

QStringList mpirun(int ranks)
{
    return {QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-n"),
            QString::number(ranks), QStringLiteral(LOCO_BIN)};
}

// Failure training with scenarios drawn at random and re-ranked after
// iteration 10 (a batch of every single failure): the batches carry changing
// scenarios to the workers, and the checkpoint of the spread run resumes in
// one process to the same end as a run that never used MPI.
TEST(Mpi, OneOptimizationSpreadsItsBatchesOverRanks)
{
    QTemporaryDir dir;
    const QStringList optimize{QStringLiteral("optimize"), kSourceDir + QStringLiteral("/robots/snake3.grid"),
                               QStringLiteral("--cpg"), QStringLiteral("sine"), QStringLiteral("--method"),
                               QStringLiteral("pso"), QStringLiteral("--seconds"), QStringLiteral("2"),
                               QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--failures"),
                               QStringLiteral("worst:1:2"), QStringLiteral("--json")};
    const Result single = loco(optimize + QStringList{QStringLiteral("--iterations"), QStringLiteral("14")});
    ASSERT_EQ(single.exitCode, 0) << single.err.toStdString();

    const QString checkpoint = dir.filePath(QStringLiteral("run.ckpt"));
    const Result spread = runProgram(QStringLiteral(LOCO_MPIEXEC),
                                     mpirun(3) + optimize
                                         + QStringList{QStringLiteral("--iterations"), QStringLiteral("11"),
                                                       QStringLiteral("--checkpoint"), checkpoint});
    ASSERT_EQ(spread.exitCode, 0) << spread.err.toStdString() << spread.out.toStdString();
    EXPECT_TRUE(spread.err.contains(QStringLiteral("spreading every batch over 3 MPI ranks"))) << spread.err.toStdString();
    // One JSON summary: the workers print nothing.
    EXPECT_EQ(spread.out.count(QStringLiteral("\"best_fitness\"")), 1) << spread.out.toStdString();

    const Result resumed = loco(optimize + QStringList{QStringLiteral("--iterations"), QStringLiteral("14"),
                                                       QStringLiteral("--resume"), checkpoint});
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    const QJsonObject a = QJsonDocument::fromJson(single.out.toUtf8()).object();
    const QJsonObject b = QJsonDocument::fromJson(resumed.out.toUtf8()).object();
    ASSERT_FALSE(a.isEmpty());
    EXPECT_EQ(a.value(QStringLiteral("best_parameters")), b.value(QStringLiteral("best_parameters")));
    EXPECT_EQ(a.value(QStringLiteral("best_fitness")), b.value(QStringLiteral("best_fitness")));
    EXPECT_EQ(a.value(QStringLiteral("true_evaluations")), b.value(QStringLiteral("true_evaluations")));
}

// Training across physics ranges: a batch's jobs are candidate × scenario ×
// drawn physics, and every rank draws the same physics from the run's seed.
TEST(Mpi, AnOptimizationAcrossPhysicsRangesSpreadsToTheSameResult)
{
    QTemporaryDir dir;
    const QString ranges = writeFile(dir.filePath(QStringLiteral("ranges.json")),
                                     QByteArray(R"({"friction": [0.5, 1.2], "gain": [3, 6], "samples": 3})"));
    const QStringList optimize{QStringLiteral("optimize"), kSourceDir + QStringLiteral("/robots/snake3.grid"),
                               QStringLiteral("--method"), QStringLiteral("pso"), QStringLiteral("--seconds"),
                               QStringLiteral("2"), QStringLiteral("--threads"), QStringLiteral("1"),
                               QStringLiteral("--failures"), QStringLiteral("random:1:2"), QStringLiteral("--iterations"),
                               QStringLiteral("3"), QStringLiteral("--physics-ranges"), ranges, QStringLiteral("--json")};
    const Result single = loco(optimize);
    ASSERT_EQ(single.exitCode, 0) << single.err.toStdString();
    const Result spread = runProgram(QStringLiteral(LOCO_MPIEXEC), mpirun(3) + optimize);
    ASSERT_EQ(spread.exitCode, 0) << spread.err.toStdString() << spread.out.toStdString();
    EXPECT_TRUE(spread.err.contains(QStringLiteral("spreading every batch over 3 MPI ranks"))) << spread.err.toStdString();
    const QJsonObject a = QJsonDocument::fromJson(single.out.toUtf8()).object();
    const QJsonObject b = QJsonDocument::fromJson(spread.out.toUtf8()).object();
    ASSERT_FALSE(a.isEmpty());
    EXPECT_EQ(a.value(QStringLiteral("best_parameters")), b.value(QStringLiteral("best_parameters")));
    EXPECT_EQ(a.value(QStringLiteral("best_fitness")), b.value(QStringLiteral("best_fitness")));
    EXPECT_EQ(a.value(QStringLiteral("true_evaluations")).toDouble(), 3 * 20 * 2 * 3);
    EXPECT_EQ(a.value(QStringLiteral("true_evaluations")), b.value(QStringLiteral("true_evaluations")));
}

// Every rank must read the same robot: a worker that cannot is a clear error
// on rank 0, not a hang.
TEST(Mpi, OptimizationRefusesRanksThatReadDifferentRobots)
{
    QTemporaryDir dir;
    // Rank-dependent robot path: only rank 0's file exists.
    const QString script = writeFile(dir.filePath(QStringLiteral("rank.sh")),
                                     QByteArray("#!/bin/sh\nexec \"$0.loco\" optimize \"$1/robot$OMPI_COMM_WORLD_RANK.grid\" "
                                                "--iterations 1 --seconds 1\n"));
    QFile::setPermissions(script, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    ASSERT_TRUE(QFile::link(QStringLiteral(LOCO_BIN), script + QStringLiteral(".loco")));
    ASSERT_TRUE(QFile::copy(kSourceDir + QStringLiteral("/robots/snake3.grid"), dir.filePath(QStringLiteral("robot0.grid"))));
    const Result mixed = runProgram(QStringLiteral(LOCO_MPIEXEC),
                                    {QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"),
                                     QStringLiteral("-n"), QStringLiteral("2"), script, dir.path()},
                                    60000);
    EXPECT_NE(mixed.exitCode, 0);
    EXPECT_TRUE(mixed.err.contains(QStringLiteral("another MPI rank could not read the robot"))) << mixed.err.toStdString();
}

} // namespace
} // namespace loco
