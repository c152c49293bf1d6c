// SPDX-License-Identifier: GPL-3.0-or-later
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <map>
#include <ostream>
#include <string>

#include "clirunner.h"

namespace loco {
namespace {

using namespace loco::clitest;

QJsonObject infoJson(const QString &file)
{
    const Result run = loco({QStringLiteral("info"), QStringLiteral("--json"), file});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_EQ(run.err, QString());
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(run.out.toUtf8(), &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    EXPECT_TRUE(doc.isObject());
    return doc.object();
}

QList<int> intList(const QJsonValue &value)
{
    QList<int> ints;
    for (const QJsonValue &v : value.toArray()) {
        EXPECT_TRUE(v.isDouble());
        ints.append(v.toInt());
    }
    return ints;
}

TEST(Cli, Version)
{
    for (const char *flag : {"--version", "-v"}) {
        const Result run = loco({QString::fromLatin1(flag)});
        EXPECT_EQ(run.exitCode, 0) << flag;
        EXPECT_EQ(run.out, QStringLiteral("loco " LOCO_VERSION "\n"));
        EXPECT_TRUE(QRegularExpression(QStringLiteral("^loco \\d+\\.\\d+\\.\\d+\n$")).match(run.out).hasMatch());
        EXPECT_EQ(run.err, QString());
    }
}

TEST(Cli, Help)
{
    for (const char *flag : {"--help", "-h", "help"}) {
        const Result run = loco({QString::fromLatin1(flag)});
        EXPECT_EQ(run.exitCode, 0) << flag;
        EXPECT_TRUE(run.out.startsWith(QStringLiteral("Usage: loco VERB"))) << run.out.toStdString();
        EXPECT_TRUE(run.out.contains(QStringLiteral("validate FILE...")));
        EXPECT_TRUE(run.out.contains(QStringLiteral("info FILE [--json]")));
        EXPECT_TRUE(run.out.contains(QStringLiteral("Exit status: 0 success, 1 runtime failure, 2 bad input")));
        EXPECT_EQ(run.err, QString());
    }
    const Result validate = loco({QStringLiteral("validate"), QStringLiteral("--help")});
    EXPECT_EQ(validate.exitCode, 0);
    EXPECT_TRUE(validate.out.contains(QStringLiteral("--quiet")));
    const Result info = loco({QStringLiteral("info"), QStringLiteral("--help")});
    EXPECT_EQ(info.exitCode, 0);
    EXPECT_TRUE(info.out.contains(QStringLiteral("--json")));
}

TEST(Cli, NoArgumentsIsAUsageError)
{
    const Result run = loco({});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.out, QString());
    EXPECT_TRUE(run.err.startsWith(QStringLiteral("Usage: loco VERB")));
}

TEST(Cli, UnknownVerb)
{
    const Result run = loco({QStringLiteral("frobnicate"), QStringLiteral("robots/snake5.grid")});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.out, QString());
    EXPECT_TRUE(run.err.startsWith(QStringLiteral("loco: unknown verb 'frobnicate'\n"))) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains(QStringLiteral("Usage: loco VERB")));
}

TEST(Cli, ValidateEveryShippedRobot)
{
    const std::map<QString, int> moduleCounts{
        {QStringLiteral("cross"), 5},  {QStringLiteral("lizard"), 10}, {QStringLiteral("quadruped"), 16},
        {QStringLiteral("s-shape"), 5}, {QStringLiteral("snake3"), 3}, {QStringLiteral("snake4"), 4},
        {QStringLiteral("snake5"), 5},
    };
    const QStringList files = robotFiles();
    ASSERT_GE(files.size(), 7);
    QStringList expected;
    for (const QString &file : files) {
        const QString stem = file.mid(7).chopped(5);
        ASSERT_TRUE(moduleCounts.count(stem)) << "new robot file without expectation: " << file.toStdString();
        expected.append(QStringLiteral("%1: ok (%2, %3 modules)").arg(file, stem).arg(moduleCounts.at(stem)));
    }
    const Result run = loco(QStringList{QStringLiteral("validate")} + files);
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_EQ(lines(run.out), expected);
    EXPECT_EQ(run.err, QString());

    const Result quiet = loco(QStringList{QStringLiteral("validate"), QStringLiteral("-q")} + files);
    EXPECT_EQ(quiet.exitCode, 0);
    EXPECT_EQ(quiet.out, QString());
    EXPECT_EQ(quiet.err, QString());
}

TEST(Cli, ValidateBadFile)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString bad = writeTemp(tmp, QStringLiteral("bad.grid"), "name: bad\n>>x\n");
    const Result run = loco({QStringLiteral("validate"), bad});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.out, QString());
    EXPECT_EQ(lines(run.err),
              (QStringList{bad + QStringLiteral(":2:3: unknown character 'x'") + kExpected,
                           QStringLiteral("1 of 1 files invalid")}));
    const QRegularExpression located(QStringLiteral("^(.+):(\\d+):(\\d+): (.+)$"));
    const auto match = located.match(lines(run.err).front());
    ASSERT_TRUE(match.hasMatch());
    EXPECT_EQ(match.captured(1), bad);
    EXPECT_EQ(match.captured(2), QStringLiteral("2"));
    EXPECT_EQ(match.captured(3), QStringLiteral("3"));
}

TEST(Cli, ValidateReportsEveryBadFile)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString bad1 = writeTemp(tmp, QStringLiteral("one.grid"), ">>x\n");
    const QString bad2 = writeTemp(tmp, QStringLiteral("two.grid"), "format: 2\n>>\n>\t>\n");
    const QString bad3 = writeTemp(tmp, QStringLiteral("three.grid"), ">> >>\n");
    const QString missing = tmp.filePath(QStringLiteral("missing.grid"));
    const Result run = loco({QStringLiteral("validate"), bad1, QStringLiteral("robots/snake3.grid"), bad2, missing,
                          QStringLiteral("robots"), bad3});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(lines(run.out), QStringList{QStringLiteral("robots/snake3.grid: ok (snake3, 3 modules)")});
    EXPECT_EQ(lines(run.err),
              (QStringList{
                  bad1 + QStringLiteral(":1:3: unknown character 'x'") + kExpected,
                  bad2 + QStringLiteral(":1:9: malformed header: unsupported format version '2' (this version "
                                        "reads format 1)"),
                  bad2 + QStringLiteral(":3:2: tab character in the grid; use '.' or spaces for empty cells"),
                  missing + QStringLiteral(": cannot open: no such file"),
                  QStringLiteral("robots: cannot open: is a directory, expected a .grid file"),
                  bad3 + QStringLiteral(":1:4: the organism is in 2 disconnected parts: modules 1, 2; modules 3, 4 "
                                        "(modules dock only to the four side neighbours)"),
                  QStringLiteral("5 of 6 files invalid"),
              }));
}

TEST(Cli, ValidateUsageErrors)
{
    const Result none = loco({QStringLiteral("validate")});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_EQ(none.err, QStringLiteral("loco validate: no files given; usage: loco validate FILE...\n"));
    const Result bogus = loco({QStringLiteral("validate"), QStringLiteral("--bogus"), QStringLiteral("robots/snake5.grid")});
    EXPECT_EQ(bogus.exitCode, 2);
    EXPECT_TRUE(bogus.err.startsWith(QStringLiteral("loco validate: "))) << bogus.err.toStdString();
    EXPECT_TRUE(bogus.err.contains(QStringLiteral("bogus")));
    EXPECT_EQ(bogus.out, QString());
}

TEST(Cli, InfoTable)
{
    const Result run = loco({QStringLiteral("info"), QStringLiteral("robots/snake5.grid")});
    EXPECT_EQ(run.exitCode, 0) << run.err.toStdString();
    EXPECT_EQ(run.err, QString());
    EXPECT_EQ(lines(run.out),
              (QStringList{
                  QStringLiteral("snake5"),
                  QStringLiteral("Five modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6)."),
                  QStringLiteral("hash: ") + kSnake5Hash,
                  QStringLiteral("5 modules in 1 x 5 cells"),
                  QString(),
                  QStringLiteral("  id  row  col  orient hinge axis  docked neighbours"),
                  QStringLiteral("   1    0    0  >      pitch -y    2 (east)"),
                  QStringLiteral("   2    0    1  >      pitch -y    3 (east), 1 (west)"),
                  QStringLiteral("   3    0    2  >      pitch -y    4 (east), 2 (west)"),
                  QStringLiteral("   4    0    3  >      pitch -y    5 (east), 3 (west)"),
                  QStringLiteral("   5    0    4  >      pitch -y    4 (west)"),
                  QString(),
                  QStringLiteral("CPG parameters: sine 15 (3m), nonlinear and nonlinear-2s 55 (2m^2+m), fb-nonlinear 35 (m^2+2m)"),
              }));
}

TEST(Cli, InfoTableCross)
{
    const Result run = loco({QStringLiteral("info"), QStringLiteral("robots/cross.grid")});
    EXPECT_EQ(run.exitCode, 0);
    const QStringList out = lines(run.out);
    EXPECT_TRUE(out.contains(QStringLiteral("   3    1    1  >      pitch -y    4 (east), 1 (north), 2 (west), 5 (south)")))
        << run.out.toStdString();
    EXPECT_TRUE(out.contains(QStringLiteral("   1    0    1  ^      pitch +x    3 (south)")));
    EXPECT_TRUE(out.contains(QStringLiteral("   5    2    1  v      pitch -x    3 (north)")));
}

TEST(Cli, InfoJsonSnake5)
{
    const QJsonObject info = infoJson(QStringLiteral("robots/snake5.grid"));
    EXPECT_EQ(info.value(QStringLiteral("name")).toString(), QStringLiteral("snake5"));
    EXPECT_EQ(info.value(QStringLiteral("description")).toString(),
              QStringLiteral("Five modules in a row, every hinge pitching in the x-z plane (thesis 4.2.6)."));
    EXPECT_EQ(info.value(QStringLiteral("hash")).toString(), kSnake5Hash);
    EXPECT_EQ(info.value(QStringLiteral("rows")).toInt(), 1);
    EXPECT_EQ(info.value(QStringLiteral("columns")).toInt(), 5);

    const QJsonArray modules = info.value(QStringLiteral("modules")).toArray();
    ASSERT_EQ(modules.size(), 5);
    const QList<QList<int>> neighbors{{2}, {3, 1}, {4, 2}, {5, 3}, {4}};
    for (int i = 0; i < 5; ++i) {
        SCOPED_TRACE(i + 1);
        const QJsonObject m = modules.at(i).toObject();
        EXPECT_EQ(m.value(QStringLiteral("id")).toInt(), i + 1);
        EXPECT_EQ(m.value(QStringLiteral("row")).toInt(), 0);
        EXPECT_EQ(m.value(QStringLiteral("col")).toInt(), i);
        EXPECT_EQ(intList(m.value(QStringLiteral("neighbors"))), neighbors.at(i));
        EXPECT_EQ(m.value(QStringLiteral("orientation")).toString(), QStringLiteral(">"));
        EXPECT_EQ(m.value(QStringLiteral("hinge")).toString(), QStringLiteral("pitch"));
        EXPECT_EQ(m.value(QStringLiteral("axis")).toString(), QStringLiteral("-y"));
        EXPECT_EQ(m.value(QStringLiteral("head")).toString(), QStringLiteral("east"));
    }
    const QJsonObject sides = modules.at(1).toObject().value(QStringLiteral("neighbor_sides")).toObject();
    EXPECT_EQ(sides.size(), 2);
    EXPECT_EQ(sides.value(QStringLiteral("east")).toInt(), 3);
    EXPECT_EQ(sides.value(QStringLiteral("west")).toInt(), 1);

    const QJsonObject counts = info.value(QStringLiteral("parameter_counts")).toObject();
    EXPECT_EQ(counts.value(QStringLiteral("sine")).toInt(), 15);
    EXPECT_EQ(counts.value(QStringLiteral("nonlinear")).toInt(), 55);
    EXPECT_EQ(counts.value(QStringLiteral("fb_nonlinear")).toInt(), 35);

    const Result after = loco({QStringLiteral("info"), QStringLiteral("robots/snake5.grid"), QStringLiteral("--json")});
    EXPECT_EQ(after.exitCode, 0);
    EXPECT_EQ(QJsonDocument::fromJson(after.out.toUtf8()).object(), info);
}

TEST(Cli, InfoJsonOtherRobots)
{
    const QJsonObject cross = infoJson(QStringLiteral("robots/cross.grid"));
    const QJsonArray crossModules = cross.value(QStringLiteral("modules")).toArray();
    ASSERT_EQ(crossModules.size(), 5);
    EXPECT_EQ(intList(crossModules.at(2).toObject().value(QStringLiteral("neighbors"))), (QList<int>{4, 1, 2, 5}));
    EXPECT_EQ(crossModules.at(0).toObject().value(QStringLiteral("col")).toInt(), 1);
    EXPECT_EQ(crossModules.at(4).toObject().value(QStringLiteral("row")).toInt(), 2);

    const QJsonObject quadruped = infoJson(QStringLiteral("robots/quadruped.grid"));
    EXPECT_EQ(quadruped.value(QStringLiteral("modules")).toArray().size(), 16);
    const QJsonObject counts = quadruped.value(QStringLiteral("parameter_counts")).toObject();
    EXPECT_EQ(counts.value(QStringLiteral("sine")).toInt(), 48);
    EXPECT_EQ(counts.value(QStringLiteral("nonlinear")).toInt(), 528);
    EXPECT_EQ(counts.value(QStringLiteral("fb_nonlinear")).toInt(), 288);

    const QJsonObject lizard = infoJson(QStringLiteral("robots/lizard.grid"));
    const QJsonObject spine = lizard.value(QStringLiteral("modules")).toArray().at(2).toObject();
    EXPECT_EQ(spine.value(QStringLiteral("hinge")).toString(), QStringLiteral("yaw"));
    EXPECT_EQ(spine.value(QStringLiteral("axis")).toString(), QStringLiteral("+z"));
    EXPECT_EQ(lizard.value(QStringLiteral("parameter_counts")).toObject().value(QStringLiteral("nonlinear")).toInt(),
              210);
}

TEST(Cli, InfoJsonKeepsUtf8Names)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString path = writeTemp(tmp, QStringLiteral("lizard.grid"), "name: je\xC5\xA1t\xC4\x9Brka\n>>\n");
    const QJsonObject info = infoJson(path);
    EXPECT_EQ(info.value(QStringLiteral("name")).toString(), QString::fromUtf8("je\xC5\xA1t\xC4\x9Brka"));
}

TEST(Cli, InfoOnDirectory)
{
    const Result run = loco({QStringLiteral("info"), QStringLiteral("robots")});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.out, QString());
    EXPECT_EQ(run.err, QStringLiteral("robots: cannot open: is a directory, expected a .grid file\n"));
    const Result json = loco({QStringLiteral("info"), QStringLiteral("--json"), QStringLiteral("robots")});
    EXPECT_EQ(json.exitCode, 2);
    EXPECT_EQ(json.out, QString());
}

TEST(Cli, InfoOnBadFile)
{
    const QTemporaryDir tmp;
    ASSERT_TRUE(tmp.isValid());
    const QString bad = writeTemp(tmp, QStringLiteral("bad.grid"), ">.\n.>\n");
    const Result run = loco({QStringLiteral("info"), QStringLiteral("--json"), bad});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.out, QString());
    EXPECT_EQ(run.err, bad + QStringLiteral(":2:2: the organism is in 2 disconnected parts: module 1; module 2 "
                                            "(modules dock only to the four side neighbours)\n"));
}

TEST(Cli, InfoUsageErrors)
{
    const QString usage = QStringLiteral("loco info: expected exactly one FILE; usage: loco info FILE [--json]\n");
    const Result none = loco({QStringLiteral("info")});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_EQ(none.err, usage);
    const Result two = loco({QStringLiteral("info"), QStringLiteral("robots/snake3.grid"), QStringLiteral("robots/snake4.grid")});
    EXPECT_EQ(two.exitCode, 2);
    EXPECT_EQ(two.err, usage);
    EXPECT_EQ(two.out, QString());
}

} // namespace
} // namespace loco
