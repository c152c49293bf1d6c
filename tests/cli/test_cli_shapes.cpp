// SPDX-License-Identifier: GPL-3.0-or-later
// loco shapes through the real binary: bad options, --count, the files of
// DIR with the gallery's thumbnails, Ctrl-C and --resume to the same ranking.
#include "clirunner.h"

#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QThread>

#include <csignal>

namespace loco {
namespace {

using namespace loco::clitest;

// Two pitching modules, tiny budgets: every robot scored in a few seconds.
QStringList quickArgs(const QString &out, const QStringList &extra = {})
{
    return QStringList{QStringLiteral("shapes"),        QStringLiteral("--modules"),      QStringLiteral("2"),
                       QStringLiteral("--orientations"), QStringLiteral("><^v"),          QStringLiteral("--first-budget"),
                       QStringLiteral("16"),             QStringLiteral("--final-budget"), QStringLiteral("32"),
                       QStringLiteral("--population"),   QStringLiteral("6"),              QStringLiteral("--seconds"),
                       QStringLiteral("2"),              QStringLiteral("--threads"),      QStringLiteral("2"),
                       QStringLiteral("--out"),          out}
           + extra;
}

// Three modules of any orientation: mutations, stopped by a total budget.
QStringList evolutionArgs(const QString &out, const QStringList &extra = {})
{
    return QStringList{QStringLiteral("shapes"),        QStringLiteral("--modules"),      QStringLiteral("3"),
                       QStringLiteral("--first-budget"), QStringLiteral("16"),             QStringLiteral("--final-budget"),
                       QStringLiteral("32"),             QStringLiteral("--population"),   QStringLiteral("4"),
                       QStringLiteral("--evaluations"),  QStringLiteral("500"),            QStringLiteral("--seconds"),
                       QStringLiteral("2"),              QStringLiteral("--seed"),         QStringLiteral("4"),
                       QStringLiteral("--threads"),      QStringLiteral("2"),              QStringLiteral("--out"),
                       out}
           + extra;
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QJsonObject readJson(const QString &path)
{
    return QJsonDocument::fromJson(readAll(path)).object();
}

// The ranking as rank, key and score: what a resume must give again.
QStringList rankingOf(const QString &dir)
{
    QStringList out;
    for (const QJsonValue &v : readJson(QDir(dir).filePath(QStringLiteral("ranking.json")))
                                   .value(QStringLiteral("shapes"))
                                   .toArray()) {
        const QJsonObject o = v.toObject();
        out.append(QStringLiteral("%1 %2 %3 %4")
                       .arg(o.value(QStringLiteral("rank")).toInt())
                       .arg(o.value(QStringLiteral("key")).toString())
                       .arg(o.value(QStringLiteral("score")).toDouble(), 0, 'g', 17)
                       .arg(o.value(QStringLiteral("evaluations")).toString()));
    }
    return out;
}

TEST(CliShapes, BadOptionsExitTwoNamingTheOption)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out"));
    const std::vector<std::pair<QStringList, QString>> cases{
        {{QStringLiteral("--modules"), QStringLiteral("0")}, QStringLiteral("--modules: must be 1..64")},
        {{QStringLiteral("--modules"), QStringLiteral("65")}, QStringLiteral("--modules: must be 1..64")},
        {{QStringLiteral("--modules"), QStringLiteral("five")}, QStringLiteral("--modules: expects a whole number")},
        {{QStringLiteral("--min-modules"), QStringLiteral("3")}, QStringLiteral("--min-modules")},
        {{QStringLiteral("--orientations"), QStringLiteral(">x")}, QStringLiteral("--orientations")},
        {{QStringLiteral("--first-budget"), QStringLiteral("0")}, QStringLiteral("--first-budget")},
        {{QStringLiteral("--final-budget"), QStringLiteral("8")}, QStringLiteral("--final-budget")},
        {{QStringLiteral("--population"), QStringLiteral("0")}, QStringLiteral("--population")},
        {{QStringLiteral("--minutes"), QStringLiteral("-1")}, QStringLiteral("--minutes")},
        {{QStringLiteral("--evaluations"), QStringLiteral("0")}, QStringLiteral("--evaluations")},
        {{QStringLiteral("--failures"), QStringLiteral("pairs")}, QStringLiteral("--failures")},
        {{QStringLiteral("--aggregate"), QStringLiteral("max")}, QStringLiteral("--aggregate")},
        {{QStringLiteral("--failure-weight"), QStringLiteral("2")}, QStringLiteral("--failure-weight")},
        {{QStringLiteral("--module-penalty"), QStringLiteral("-1")}, QStringLiteral("--module-penalty")},
        {{QStringLiteral("--seconds"), QStringLiteral("0")}, QStringLiteral("--seconds")},
        {{QStringLiteral("--seed"), QStringLiteral("-2")}, QStringLiteral("--seed")},
        {{QStringLiteral("--threads"), QStringLiteral("-1")}, QStringLiteral("--threads")},
        {{QStringLiteral("--friction"), QStringLiteral("-1")}, QStringLiteral("--friction")},
        {{QStringLiteral("--start"), QStringLiteral("robots/snake5.grid")}, QStringLiteral("--start")},
        {{QStringLiteral("--start"), QStringLiteral("robots/none.grid")}, QStringLiteral("robots/none.grid")},
        {{QStringLiteral("--count"), QStringLiteral("9")}, QStringLiteral("--count")},
    };
    for (const auto &[extra, message] : cases) {
        const Result r = loco(quickArgs(out, extra));
        EXPECT_EQ(r.exitCode, 2) << extra.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(r.err.contains(message)) << extra.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
    }
    const Result noModules = loco({QStringLiteral("shapes"), QStringLiteral("--out"), out});
    EXPECT_EQ(noModules.exitCode, 2);
    EXPECT_TRUE(noModules.err.contains(QStringLiteral("--modules"))) << noModules.err.toStdString();
    const Result noOut = loco({QStringLiteral("shapes"), QStringLiteral("--modules"), QStringLiteral("2")});
    EXPECT_EQ(noOut.exitCode, 2);
    EXPECT_TRUE(noOut.err.contains(QStringLiteral("--out"))) << noOut.err.toStdString();
    EXPECT_FALSE(QFile::exists(out)); // nothing written on bad input

    const Result help = loco({QStringLiteral("shapes"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("--first-budget")) && help.out.contains(QStringLiteral("--resume")));
    EXPECT_TRUE(loco({QStringLiteral("--help")}).out.contains(QStringLiteral("shapes --modules N")));
}

TEST(CliShapes, CountFourPrintsTheKnownCounts)
{
    const Result r = loco({QStringLiteral("shapes"), QStringLiteral("--count"), QStringLiteral("4"),
                           QStringLiteral("--orientations"), QStringLiteral("><^v")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    // 19 fixed and 5 free tetrominoes; 19 x 8^4 and 19 x 4^4 placements.
    EXPECT_TRUE(r.out.contains(QStringLiteral("4 modules: 19 fixed footprints, 5 free footprints"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QRegularExpression(QStringLiteral("\\nall +77824 +\\d+\\n")))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QRegularExpression(QStringLiteral("\\n[><^v]{4} +4864 +\\d+\\n")))) << r.out.toStdString();
    int footprints = 0;
    for (const QString &line : lines(r.out))
        footprints += line.startsWith(QStringLiteral("  ")) ? 1 : 0;
    EXPECT_EQ(footprints, 5);
}

TEST(CliShapes, AQuickRunWritesEveryShapeTheRankingAndAGalleryOfRealThumbnails)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("shapes"));
    const Result r = loco(quickArgs(out));
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("wrote"))) << r.out.toStdString();
    const QDir d(out);
    for (const char *name : {"search.json", "ranking.csv", "ranking.json", "index.html"})
        EXPECT_TRUE(QFile::exists(d.filePath(QLatin1String(name)))) << name;

    const QJsonObject ranking = readJson(d.filePath(QStringLiteral("ranking.json")));
    EXPECT_EQ(ranking.value(QStringLiteral("format")).toString(), QStringLiteral("locostudio-shape-ranking"));
    EXPECT_TRUE(ranking.value(QStringLiteral("tool")).toString().startsWith(QStringLiteral("loco ")));
    EXPECT_EQ(ranking.value(QStringLiteral("settings")).toObject().value(QStringLiteral("modules")).toInt(), 2);
    EXPECT_TRUE(ranking.value(QStringLiteral("plan")).toObject().contains(QStringLiteral("promotions")));
    EXPECT_TRUE(ranking.value(QStringLiteral("finished")).toBool());
    const QJsonArray shapes = ranking.value(QStringLiteral("shapes")).toArray();
    ASSERT_GE(shapes.size(), 4);
    const QString page = QString::fromUtf8(readAll(d.filePath(QStringLiteral("index.html"))));
    EXPECT_TRUE(page.startsWith(QStringLiteral("<!DOCTYPE html>")) && page.trimmed().endsWith(QStringLiteral("</html>")));
    EXPECT_FALSE(page.contains(QStringLiteral("<script")));
    for (const QJsonValue &v : shapes) {
        const QString name = v.toObject().value(QStringLiteral("name")).toString();
        EXPECT_TRUE(QFile::exists(d.filePath(name + QStringLiteral(".grid")))) << name.toStdString();
        EXPECT_TRUE(QFile::exists(d.filePath(name + QStringLiteral(".gait.json")))) << name.toStdString();
        EXPECT_TRUE(page.contains(QStringLiteral("src=\"%1.png\"").arg(name))) << name.toStdString();
        // The shape's own file and gait simulate: loco reads them back.
        const Result sim = loco({QStringLiteral("simulate"), d.filePath(name + QStringLiteral(".grid")),
                                 QStringLiteral("--gait"), d.filePath(name + QStringLiteral(".gait.json")),
                                 QStringLiteral("--seconds"), QStringLiteral("1")});
        EXPECT_EQ(sim.exitCode, 0) << sim.err.toStdString();
    }
    // Every image the page shows exists and is a real picture, not blank.
    const QRegularExpression img(QStringLiteral("src=\"([^\"]+)\""));
    int images = 0;
    for (auto it = img.globalMatch(page); it.hasNext();) {
        const QString file = d.filePath(it.next().captured(1));
        const QImage image(file);
        ASSERT_FALSE(image.isNull()) << file.toStdString();
        EXPECT_EQ(image.width(), 200);
        std::set<QRgb> colours;
        for (int y = 0; y < image.height(); y += 7)
            for (int x = 0; x < image.width(); x += 7)
                colours.insert(image.pixel(x, y));
        EXPECT_GT(colours.size(), 3u) << file.toStdString();
        ++images;
    }
    EXPECT_EQ(images, shapes.size());
    const QStringList csv = lines(QString::fromUtf8(readAll(d.filePath(QStringLiteral("ranking.csv")))));
    EXPECT_EQ(csv.size(), shapes.size() + 1);
    EXPECT_TRUE(csv.front().startsWith(QStringLiteral("rank,shape,key,modules,score")));

    // A second run into the same DIR would mix two searches: refused.
    const Result again = loco(quickArgs(out));
    EXPECT_EQ(again.exitCode, 2);
    EXPECT_TRUE(again.err.contains(QStringLiteral("--resume"))) << again.err.toStdString();
}

TEST(CliShapes, ResumeAfterCtrlCGivesTheSameRanking)
{
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("whole"));
    const Result uninterrupted = loco(evolutionArgs(whole));
    ASSERT_EQ(uninterrupted.exitCode, 0) << uninterrupted.err.toStdString();
    const QStringList expected = rankingOf(whole);
    ASSERT_GE(expected.size(), 4);

    const QString out = dir.filePath(QStringLiteral("stopped"));
    const QString state = QDir(out).filePath(QStringLiteral("search.json"));
    QProcess process;
    process.setWorkingDirectory(kSourceDir);
    process.start(QStringLiteral(LOCO_BIN), evolutionArgs(out));
    ASSERT_TRUE(process.waitForStarted(30000));
    for (int waited = 0; waited < 1200 && !QFile::exists(state); ++waited)
        QThread::msleep(25);
    ASSERT_TRUE(QFile::exists(state)) << "no shape scored";
    ::kill(static_cast<pid_t>(process.processId()), SIGINT);
    ASSERT_TRUE(process.waitForFinished(60000));
    EXPECT_EQ(process.exitCode(), 1);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    EXPECT_TRUE(err.contains(QStringLiteral("--resume")) && err.contains(state)) << err.toStdString();
    EXPECT_FALSE(readJson(QDir(out).filePath(QStringLiteral("ranking.json"))).value(QStringLiteral("finished")).toBool());
    EXPECT_LT(rankingOf(out).size(), expected.size());

    // Other settings do not continue it, and leave it as it was.
    const QByteArray before = readAll(state);
    const Result other = loco(evolutionArgs(out, {QStringLiteral("--seed"), QStringLiteral("5"), QStringLiteral("--resume")}));
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_TRUE(other.err.contains(QStringLiteral("other settings"))) << other.err.toStdString();
    EXPECT_EQ(readAll(state), before);

    const Result resumed = loco(evolutionArgs(out, {QStringLiteral("--resume")}));
    ASSERT_EQ(resumed.exitCode, 0) << resumed.err.toStdString();
    EXPECT_TRUE(resumed.err.contains(QStringLiteral("continuing"))) << resumed.err.toStdString();
    EXPECT_EQ(rankingOf(out), expected);
}

} // namespace
} // namespace loco
