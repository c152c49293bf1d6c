// mpirun -n 3 loco experiment: rank 0 schedules and writes, two workers run;
// the study equals a single-process run of the same spec.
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

} // namespace
} // namespace loco
