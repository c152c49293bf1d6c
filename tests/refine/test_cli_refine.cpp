// SPDX-License-Identifier: GPL-3.0-or-later
// loco refine through the real binary (docs/refinement.md): a detuned gait
// improves on the emulated MuJoCo robot, the refined gait records its
// trials, a stopped run resumes from its record to the same result, and bad
// input is refused with a located error.
#include "../cli/clirunner.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

namespace loco::clitest {
namespace {

QJsonObject readJson(const QString &path)
{
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
    return QJsonDocument::fromJson(file.readAll()).object();
}

// The reference snake5 gait with its amplitudes halved.
QString halvedSnake5(const QTemporaryDir &dir)
{
    QJsonObject gait = readJson(kSourceDir + QStringLiteral("/tests/data/reference-gaits/snake5.json"));
    QJsonObject cpg = gait.value(QStringLiteral("cpg")).toObject();
    QJsonObject parameters = cpg.value(QStringLiteral("parameters")).toObject();
    for (const QString &key : parameters.keys())
        if (key.startsWith(QLatin1Char('A')))
            parameters[key] = parameters.value(key).toDouble() * 0.5;
    cpg[QStringLiteral("parameters")] = parameters;
    gait[QStringLiteral("cpg")] = cpg;
    return writeTemp(dir, QStringLiteral("half.json"), QJsonDocument(gait).toJson());
}

QStringList refineArguments(const QString &gait, const QString &out, int trials)
{
    return {QStringLiteral("refine"), gait, QStringLiteral("--emulate"), QStringLiteral("mujoco"),
            QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--trials"),
            QString::number(trials), QStringLiteral("--seconds"), QStringLiteral("5"), QStringLiteral("--out"), out,
            QStringLiteral("--json")};
}

TEST(CliRefine, ImprovesAHalvedGaitOnTheEmulatedRobotAndRecordsItsTrials)
{
    QTemporaryDir dir;
    const QString gait = halvedSnake5(dir);
    const QString out = dir.filePath(QStringLiteral("refined.json"));
    const Result run = loco(refineArguments(gait, out, 16));
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonObject summary = QJsonDocument::fromJson(run.out.toUtf8()).object();
    const QJsonArray fitness = summary.value(QStringLiteral("fitness")).toArray();
    ASSERT_EQ(fitness.size(), 16);
    const double start = fitness.at(0).toDouble();
    EXPECT_GT(summary.value(QStringLiteral("best_fitness")).toDouble(), start * 1.05);

    const QJsonObject refined = readJson(out);
    const QJsonObject block = refined.value(QStringLiteral("refinement")).toObject();
    EXPECT_EQ(block.value(QStringLiteral("method")).toString(), QStringLiteral("cmaes"));
    EXPECT_EQ(block.value(QStringLiteral("robot")).toString(), QStringLiteral("emulate mujoco"));
    EXPECT_EQ(block.value(QStringLiteral("trials")).toArray().size(), 16);
    EXPECT_EQ(block.value(QStringLiteral("best_trial")).toInt(), summary.value(QStringLiteral("best_trial")).toInt());
    EXPECT_EQ(block.value(QStringLiteral("start_gait_sha256")).toString().size(), 64);

    // The refined gait is a gait: it runs through loco refine itself again.
    const Result again = loco(refineArguments(out, dir.filePath(QStringLiteral("again.json")), 2));
    ASSERT_EQ(again.exitCode, 0) << again.err.toStdString();
    const QJsonArray second = QJsonDocument::fromJson(again.out.toUtf8()).object().value(QStringLiteral("fitness")).toArray();
    EXPECT_EQ(second.at(0).toDouble(), summary.value(QStringLiteral("best_fitness")).toDouble());
}

TEST(CliRefine, AResumedRecordEndsWhereTheUninterruptedRunEnds)
{
    QTemporaryDir dir;
    const QString gait = halvedSnake5(dir);
    const QString whole = dir.filePath(QStringLiteral("whole.json"));
    const Result uninterrupted = loco(refineArguments(gait, whole, 12));
    ASSERT_EQ(uninterrupted.exitCode, 0) << uninterrupted.err.toStdString();

    // The first 5 trials, then more on top of their record.
    const QString part = dir.filePath(QStringLiteral("part.json"));
    ASSERT_EQ(loco(refineArguments(gait, part, 5)).exitCode, 0);
    QStringList resume = refineArguments(gait, dir.filePath(QStringLiteral("resumed.json")), 12);
    resume << QStringLiteral("--resume") << part + QStringLiteral(".record.jsonl");
    const Result resumed = loco(resume);
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    const auto fitness = [](const Result &r) {
        return QJsonDocument::fromJson(r.out.toUtf8()).object().value(QStringLiteral("fitness")).toArray();
    };
    EXPECT_EQ(fitness(resumed), fitness(uninterrupted));
    EXPECT_EQ(readJson(dir.filePath(QStringLiteral("resumed.json"))).value(QStringLiteral("cpg")),
              readJson(whole).value(QStringLiteral("cpg")));

    // Another seed's candidates are not the record's: refused, nothing run.
    QStringList other = resume;
    other << QStringLiteral("--seed") << QStringLiteral("5");
    const Result refused = loco(other);
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_TRUE(refused.err.contains(QStringLiteral("part.json.record.jsonl:1:1: this record is of another refinement")))
        << refused.err.toStdString();
}

TEST(CliRefine, RefusesBadInputWithALocatedError)
{
    QTemporaryDir dir;
    const QString gait = halvedSnake5(dir);
    const QString out = dir.filePath(QStringLiteral("o.json"));
    QStringList args = refineArguments(gait, out, 5);
    args << QStringLiteral("--method") << QStringLiteral("simplex");
    Result r = loco(args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--method must be cmaes, bobyqa or lipo"))) << r.err.toStdString();

    args = refineArguments(gait, out, 5);
    args[5] = QStringLiteral("robots/cross.grid");
    r = loco(args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("made for robot 'snake5'"))) << r.err.toStdString();

    const QString broken = writeTemp(dir, QStringLiteral("broken.jsonl"), "{\"format\":\n");
    args = refineArguments(gait, out, 5);
    args << QStringLiteral("--resume") << broken;
    r = loco(args);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.startsWith(broken + QStringLiteral(":1:"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out)) << "bad input writes no gait";
}

} // namespace
} // namespace loco::clitest
