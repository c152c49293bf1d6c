// SPDX-License-Identifier: GPL-3.0-or-later
// mpirun -n 3 loco library: every rank simulates a share of each batch of
// every scenario's run and of the scoring; rank 0 writes the same file a
// single process writes.
#include "clirunner.h"

namespace loco {
namespace {

using namespace loco::clitest;

TEST(CliLibraryMpi, SameLibraryAsOneProcess)
{
    QTemporaryDir dir;
    const QStringList args{QStringLiteral("library"), kSourceDir + QStringLiteral("/robots/snake3.grid"),
                           QStringLiteral("--modes"), QStringLiteral("stuck=0,limp"), QStringLiteral("--evaluations"),
                           QStringLiteral("12"), QStringLiteral("--seconds"), QStringLiteral("2"),
                           QStringLiteral("--threads"), QStringLiteral("1"), QStringLiteral("--out")};
    const QString single = dir.filePath(QStringLiteral("one.json"));
    const Result one = loco(args + QStringList{single});
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();

    const QString spread = dir.filePath(QStringLiteral("mpi.json"));
    const testsupport::ProcessRun mpi = testsupport::runBounded(
        QStringLiteral(LOCO_MPIEXEC),
        QStringList{QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-n"),
                    QStringLiteral("3"), QStringLiteral(LOCO_BIN)}
            + args + QStringList{spread},
        120000, kSourceDir);
    ASSERT_TRUE(mpi.exitedNormally);
    ASSERT_EQ(mpi.exitCode, 0) << mpi.err.toStdString() << mpi.out.toStdString();
    EXPECT_TRUE(QString::fromUtf8(mpi.err).contains(QStringLiteral("spreading every batch over 3 MPI ranks")))
        << mpi.err.toStdString();
    // One table: the workers print nothing.
    EXPECT_EQ(QString::fromUtf8(mpi.out).count(QStringLiteral("failures: mean/worst")), 1) << mpi.out.toStdString();
    QFile a(single), b(spread);
    ASSERT_TRUE(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    EXPECT_EQ(a.readAll(), b.readAll());
}

} // namespace
} // namespace loco
