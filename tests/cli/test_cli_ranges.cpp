// SPDX-License-Identifier: GPL-3.0-or-later
// loco optimize and loco simulate with --physics-ranges through the real
// binary: located errors with exit 2, the same run on one and two threads,
// and a gait whose recorded fitness is the mean simulate finds over the
// physics its run drew.
#include "clirunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace loco {
namespace {

using namespace loco::clitest;

const QByteArray kRanges = "{\n  \"friction\": [0.5, 1.2],\n  \"gain\": [3, 6],\n  \"module_mass\": [0.9, 1.3],\n"
                           "  \"samples\": 3\n}\n";

QJsonObject parseJson(const QString &text)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text.toUtf8(), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << text.toStdString();
    return doc.object();
}

QStringList optimizeArgs(const QStringList &extra)
{
    return QStringList{QStringLiteral("optimize"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--method"),
                       QStringLiteral("pso"), QStringLiteral("--seconds"), QStringLiteral("2"), QStringLiteral("--seed"),
                       QStringLiteral("3"), QStringLiteral("--iterations"), QStringLiteral("2"),
                       QStringLiteral("--population"), QStringLiteral("6"), QStringLiteral("--json")}
           + extra;
}

class CliRanges : public ::testing::Test
{
protected:
    QTemporaryDir m_dir;
};

TEST_F(CliRanges, BadRangesFilesAreLocatedAndExitTwo)
{
    const struct
    {
        const char *text;
        const char *where;
        const char *says;
    } cases[] = {
        {"{\n  \"friction\": [0.5, 1.2],\n  \"fricton\": [1, 2]\n}\n", ":3:3: ", "unknown key \"fricton\""},
        {"{\n  \"gain\": [6, 3]\n}\n", ":2:3: ", "reversed"},
        {"{\n  \"friction\": [0.5, 11]\n}\n", ":2:3: ", "leaves the field's range [0, 10]"},
        {"{\n  \"friction\": [0.5, 1],\n  \"samples\": -1\n}\n", ":3:3: ", "samples must be a whole number"},
    };
    for (const auto &c : cases) {
        const QString path = writeTemp(m_dir, QStringLiteral("bad.json"), QByteArray(c.text));
        for (const QStringList &args :
             {optimizeArgs({QStringLiteral("--physics-ranges"), path}),
              QStringList{QStringLiteral("simulate"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--gait"),
                          QStringLiteral("tests/data/reference-gaits/snake5.json"), QStringLiteral("--physics-ranges"), path}}) {
            const Result r = loco(args);
            EXPECT_EQ(r.exitCode, 2) << args.join(QLatin1Char(' ')).toStdString();
            EXPECT_TRUE(r.err.startsWith(path + QLatin1String(c.where))) << r.err.toStdString();
            EXPECT_TRUE(r.err.contains(QLatin1String(c.says))) << r.err.toStdString();
            EXPECT_TRUE(r.out.isEmpty());
        }
    }
}

TEST_F(CliRanges, OptimizationIsTheSameOnOneAndTwoThreadsAndSimulateReproducesItsMean)
{
    const QString ranges = writeTemp(m_dir, QStringLiteral("ranges.json"), kRanges);
    const QString gait = m_dir.filePath(QStringLiteral("best.json"));
    const Result one = loco(optimizeArgs({QStringLiteral("--physics-ranges"), ranges, QStringLiteral("--threads"),
                                          QStringLiteral("1")}));
    const Result two = loco(optimizeArgs({QStringLiteral("--physics-ranges"), ranges, QStringLiteral("--threads"),
                                          QStringLiteral("2"), QStringLiteral("--out"), gait}));
    const Result plain = loco(optimizeArgs({QStringLiteral("--threads"), QStringLiteral("2")}));
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();
    ASSERT_EQ(two.exitCode, 0) << two.err.toStdString();
    ASSERT_EQ(plain.exitCode, 0) << plain.err.toStdString();
    const QJsonObject a = parseJson(one.out), b = parseJson(two.out), c = parseJson(plain.out);
    EXPECT_EQ(a[QStringLiteral("best_parameters")], b[QStringLiteral("best_parameters")]);
    EXPECT_EQ(a[QStringLiteral("best_fitness")].toDouble(), b[QStringLiteral("best_fitness")].toDouble());
    EXPECT_NE(a[QStringLiteral("best_fitness")].toDouble(), c[QStringLiteral("best_fitness")].toDouble());
    EXPECT_EQ(a[QStringLiteral("true_evaluations")].toDouble(), 2 * 6 * 3);
    EXPECT_EQ(c[QStringLiteral("true_evaluations")].toDouble(), 2 * 6);
    EXPECT_EQ(a[QStringLiteral("sim_ranges")].toObject()[QStringLiteral("drawn")].toArray().size(), 3);
    EXPECT_FALSE(c.contains(QStringLiteral("sim_ranges")));
    EXPECT_FALSE(c[QStringLiteral("request")].toObject().contains(QStringLiteral("sim_ranges")));

    // The gait records the ranges and its physics; simulate draws the same
    // three from the run's seed, and their mean is the run's best fitness.
    QFile file(gait);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject recorded = QJsonDocument::fromJson(file.readAll()).object()[QStringLiteral("sim_ranges")].toObject();
    EXPECT_EQ(recorded[QStringLiteral("drawn")], a[QStringLiteral("sim_ranges")].toObject()[QStringLiteral("drawn")]);
    const Result spread = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--gait"), gait,
                                QStringLiteral("--physics-ranges"), ranges, QStringLiteral("--seed"), QStringLiteral("3"),
                                QStringLiteral("--json")});
    ASSERT_EQ(spread.exitCode, 0) << spread.err.toStdString();
    const QJsonObject s = parseJson(spread.out);
    const QJsonObject fitness = s[QStringLiteral("fitness")].toObject(), dx = s[QStringLiteral("dx")].toObject();
    EXPECT_EQ(fitness[QStringLiteral("mean")].toDouble(), b[QStringLiteral("best_fitness")].toDouble());
    EXPECT_LE(fitness[QStringLiteral("worst")].toDouble(), fitness[QStringLiteral("mean")].toDouble());
    EXPECT_LE(fitness[QStringLiteral("mean")].toDouble(), fitness[QStringLiteral("best")].toDouble());
    EXPECT_LE(dx[QStringLiteral("worst")].toDouble(), dx[QStringLiteral("best")].toDouble());
    const QJsonArray physics = s[QStringLiteral("physics")].toArray();
    ASSERT_EQ(physics.size(), 3);
    for (qsizetype i = 0; i < physics.size(); ++i) {
        const QJsonObject drawn = recorded[QStringLiteral("drawn")].toArray().at(i).toObject();
        EXPECT_EQ(physics.at(i).toObject()[QStringLiteral("friction")], drawn[QStringLiteral("friction")]);
    }

    // Another seed draws other physics, so another mean.
    const Result reseeded = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--gait"),
                                  gait, QStringLiteral("--physics-ranges"), ranges, QStringLiteral("--seed"),
                                  QStringLiteral("4"), QStringLiteral("--json")});
    ASSERT_EQ(reseeded.exitCode, 0) << reseeded.err.toStdString();
    EXPECT_NE(parseJson(reseeded.out)[QStringLiteral("fitness")].toObject()[QStringLiteral("mean")].toDouble(),
              fitness[QStringLiteral("mean")].toDouble());

    // The plain text form names mean, worst and best.
    const Result text = loco({QStringLiteral("simulate"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--gait"), gait,
                              QStringLiteral("--physics-ranges"), ranges});
    ASSERT_EQ(text.exitCode, 0) << text.err.toStdString();
    EXPECT_TRUE(text.out.contains(QStringLiteral("dx         mean "))) << text.out.toStdString();
    EXPECT_TRUE(text.out.contains(QStringLiteral(" worst "))) << text.out.toStdString();
}

} // namespace
} // namespace loco
