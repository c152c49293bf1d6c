// SPDX-License-Identifier: GPL-3.0-or-later
// loco library through the real binary: bad options, the table and the
// file it writes, Ctrl-C and --resume to the same file.
#include "clirunner.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QThread>

#include <csignal>

namespace loco {
namespace {

using namespace loco::clitest;

QStringList libraryArgs(const QString &robot, const QString &out, const QStringList &extra = {})
{
    return QStringList{QStringLiteral("library"), robot, QStringLiteral("--seconds"), QStringLiteral("2"),
                       QStringLiteral("--seed"), QStringLiteral("3"), QStringLiteral("--threads"), QStringLiteral("2"),
                       QStringLiteral("--out"), out}
           + extra;
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

TEST(CliLibrary, BadOptionsExitTwoNamingTheOption)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("lib.json"));
    const QString snake3 = QStringLiteral("robots/snake3.grid");
    const std::vector<std::pair<QStringList, QString>> cases{
        {{QStringLiteral("--failures"), QStringLiteral("triples")}, QStringLiteral("--failures must be single or pairs")},
        {{QStringLiteral("--modes"), QStringLiteral("stuck=0,frozen")}, QStringLiteral("--modes:9:")},
        {{QStringLiteral("--modes"), QStringLiteral("weak")}, QStringLiteral("--modes:1:")},
        {{QStringLiteral("--evaluations"), QStringLiteral("0")}, QStringLiteral("--evaluations must be a whole number")},
        {{QStringLiteral("--evaluations"), QStringLiteral("many")}, QStringLiteral("--evaluations")},
        {{QStringLiteral("--robust-evaluations"), QStringLiteral("2.5")}, QStringLiteral("--robust-evaluations")},
        {{QStringLiteral("--threads"), QStringLiteral("-1")}, QStringLiteral("--threads")},
        {{QStringLiteral("--seed"), QStringLiteral("-4")}, QStringLiteral("--seed")},
        {{QStringLiteral("--cpg"), QStringLiteral("square")}, QStringLiteral("--cpg")},
        {{QStringLiteral("--seconds"), QStringLiteral("0")}, QStringLiteral("--seconds")},
        {{QStringLiteral("--friction"), QStringLiteral("-1")}, QStringLiteral("--friction")},
        {{QStringLiteral("--physics-ranges"), QStringLiteral("ranges.json")}, QStringLiteral("--physics-ranges")},
    };
    for (const auto &[extra, message] : cases) {
        const Result r = loco(QStringList{QStringLiteral("library"), snake3, QStringLiteral("--out"), out} + extra);
        EXPECT_EQ(r.exitCode, 2) << extra.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(r.err.contains(message)) << extra.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
    }
    const Result noOut = loco({QStringLiteral("library"), snake3});
    EXPECT_EQ(noOut.exitCode, 2);
    EXPECT_TRUE(noOut.err.contains(QStringLiteral("--out"))) << noOut.err.toStdString();
    const Result noRobot = loco({QStringLiteral("library"), QStringLiteral("--out"), out});
    EXPECT_EQ(noRobot.exitCode, 2);
    EXPECT_FALSE(QFile::exists(out)); // nothing written on bad input

    const Result help = loco({QStringLiteral("library"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("--modes")) && help.out.contains(QStringLiteral("--resume")));
    EXPECT_TRUE(loco({QStringLiteral("--help")}).out.contains(QStringLiteral("library ROBOT")));
}

TEST(CliLibrary, PrintsEachScenarioBesideHealthyAndRobustAndWritesThem)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("lib.json"));
    const Result r = loco(libraryArgs(QStringLiteral("robots/snake3.grid"), out,
                                      {QStringLiteral("--evaluations"), QStringLiteral("12")}));
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList table = lines(r.out);
    ASSERT_GE(table.size(), 6);
    EXPECT_TRUE(table[0].contains(QStringLiteral("library")) && table[0].contains(QStringLiteral("healthy"))
                && table[0].contains(QStringLiteral("robust")));
    EXPECT_TRUE(table[1].startsWith(QStringLiteral("healthy ")));
    EXPECT_TRUE(table[2].startsWith(QStringLiteral("1:stuck=0 ")));
    EXPECT_TRUE(table[4].startsWith(QStringLiteral("3:stuck=0 ")));
    EXPECT_TRUE(table[5].startsWith(QStringLiteral("failures: mean/worst")));
    EXPECT_FALSE(QFile::exists(out + QStringLiteral(".partial")));

    const QJsonObject library = QJsonDocument::fromJson(readAll(out)).object();
    EXPECT_EQ(library.value(QStringLiteral("format")).toString(), QStringLiteral("locostudio-gait-library"));
    const QJsonArray entries = library.value(QStringLiteral("entries")).toArray();
    ASSERT_EQ(entries.size(), 4);
    for (qsizetype i = 0; i < entries.size(); ++i) {
        const QJsonObject e = entries.at(i).toObject();
        EXPECT_TRUE(e.value(QStringLiteral("healthy_fitness")).isDouble());
        EXPECT_TRUE(e.value(QStringLiteral("robust_fitness")).isDouble());
        // The table's number for the scenario is the one the file keeps.
        const QString scenario = e.value(QStringLiteral("scenario")).toString();
        const QString row = table[i + 1];
        EXPECT_TRUE(row.contains(QString::number(e.value(QStringLiteral("robust_fitness")).toDouble(), 'f', 6)))
            << row.toStdString() << " / " << scenario.toStdString();
    }
    EXPECT_TRUE(library.value(QStringLiteral("robust")).isObject());
}

TEST(CliLibrary, InterruptedBuildKeepsItsGaitsAndResumesToTheSameFile)
{
    QTemporaryDir dir;
    const QStringList budget{QStringLiteral("--evaluations"), QStringLiteral("60")};
    const QString whole = dir.filePath(QStringLiteral("whole.json"));
    const Result uninterrupted = loco(libraryArgs(QStringLiteral("robots/snake4.grid"), whole, budget));
    ASSERT_EQ(uninterrupted.exitCode, 0) << uninterrupted.err.toStdString();

    // Ctrl-C once the first gait is kept.
    const QString out = dir.filePath(QStringLiteral("lib.json"));
    const QString partial = out + QStringLiteral(".partial");
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.start(QStringLiteral(LOCO_BIN), libraryArgs(QStringLiteral("robots/snake4.grid"), out, budget));
    ASSERT_TRUE(process.waitForStarted(30000));
    for (int waited = 0; waited < 1200 && !QFile::exists(partial); ++waited)
        QThread::msleep(25);
    ASSERT_TRUE(QFile::exists(partial)) << "no gait finished";
    ::kill(static_cast<pid_t>(process.processId()), SIGINT);
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 1);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    EXPECT_TRUE(err.contains(QStringLiteral("--resume")) && err.contains(partial)) << err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
    const QJsonArray kept =
        QJsonDocument::fromJson(readAll(partial)).object().value(QStringLiteral("entries")).toArray();
    EXPECT_GE(kept.size(), 1);
    EXPECT_LT(kept.size(), 5);

    // Other options do not continue it, and leave it as it was.
    const QByteArray before = readAll(partial);
    const Result other = loco(libraryArgs(QStringLiteral("robots/snake4.grid"), out,
                                          {QStringLiteral("--evaluations"), QStringLiteral("61"),
                                           QStringLiteral("--resume")}));
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_TRUE(other.err.contains(partial) && other.err.contains(QStringLiteral("other settings")))
        << other.err.toStdString();
    EXPECT_EQ(readAll(partial), before);

    // A partial file that is not a file is refused, naming it and what was expected.
    const QString folderOut = dir.filePath(QStringLiteral("folder.json"));
    ASSERT_TRUE(QDir().mkpath(folderOut + QStringLiteral(".partial")));
    const Result folder = loco(libraryArgs(QStringLiteral("robots/snake4.grid"), folderOut, budget + QStringList{QStringLiteral("--resume")}));
    EXPECT_EQ(folder.exitCode, 2);
    EXPECT_TRUE(folder.err.contains(QStringLiteral("is a directory, expected a gait library"))) << folder.err.toStdString();

    const Result resumed = loco(libraryArgs(QStringLiteral("robots/snake4.grid"), out, budget + QStringList{QStringLiteral("--resume")}));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    EXPECT_TRUE(resumed.err.contains(QStringLiteral("continuing"))) << resumed.err.toStdString();
    EXPECT_EQ(readAll(out), readAll(whole));
    // The same table; only the last line's time differs.
    EXPECT_EQ(lines(resumed.out).mid(0, lines(resumed.out).size() - 1),
              lines(uninterrupted.out).mid(0, lines(uninterrupted.out).size() - 1));
    EXPECT_FALSE(QFile::exists(partial));
}

} // namespace
} // namespace loco
