// SPDX-License-Identifier: GPL-3.0-or-later
// mpirun -n 2 loco shapes: every shape is another robot, sent to the other
// rank before its batches; rank 0 writes the ranking one process writes.
#include "clirunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {
namespace {

using namespace loco::clitest;

// Each shape as key, score and evaluations, best first.
QStringList rankingOf(const QString &dir)
{
    QFile file(QDir(dir).filePath(QStringLiteral("ranking.json")));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    QStringList out;
    for (const QJsonValue &v : QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("shapes")).toArray()) {
        const QJsonObject o = v.toObject();
        out.append(o.value(QStringLiteral("key")).toString() + QLatin1Char(' ')
                   + QString::number(o.value(QStringLiteral("score")).toDouble(), 'g', 17) + QLatin1Char(' ')
                   + o.value(QStringLiteral("evaluations")).toString());
    }
    return out;
}

TEST(CliShapesMpi, SameRankingAsOneProcess)
{
    QTemporaryDir dir;
    const QStringList args{QStringLiteral("shapes"),       QStringLiteral("--modules"),     QStringLiteral("3"),
                           QStringLiteral("--first-budget"), QStringLiteral("16"),          QStringLiteral("--final-budget"),
                           QStringLiteral("32"),           QStringLiteral("--population"),  QStringLiteral("4"),
                           QStringLiteral("--evaluations"), QStringLiteral("300"),          QStringLiteral("--seconds"),
                           QStringLiteral("2"),            QStringLiteral("--seed"),        QStringLiteral("4"),
                           QStringLiteral("--threads"),    QStringLiteral("1"),             QStringLiteral("--out")};
    const QString single = dir.filePath(QStringLiteral("one"));
    const Result one = loco(args + QStringList{single});
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();

    const QString spread = dir.filePath(QStringLiteral("mpi"));
    const testsupport::ProcessRun mpi = testsupport::runBounded(
        QStringLiteral(LOCO_MPIEXEC),
        QStringList{QStringLiteral("--allow-run-as-root"), QStringLiteral("--oversubscribe"), QStringLiteral("-n"),
                    QStringLiteral("2"), QStringLiteral(LOCO_BIN)}
            + args + QStringList{spread},
        120000, kSourceDir);
    ASSERT_TRUE(mpi.exitedNormally);
    ASSERT_EQ(mpi.exitCode, 0) << mpi.err.toStdString() << mpi.out.toStdString();
    EXPECT_TRUE(QString::fromUtf8(mpi.err).contains(QStringLiteral("spreading every batch over 2 MPI ranks")))
        << mpi.err.toStdString();
    const QStringList expected = rankingOf(single);
    ASSERT_GE(expected.size(), 4);
    EXPECT_EQ(rankingOf(spread), expected);
}

} // namespace
} // namespace loco
