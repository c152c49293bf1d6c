// SPDX-License-Identifier: GPL-3.0-or-later
#include "export/mjcfwriter.h"
#include "export/urdfwriter.h"

#include "exportsupport.h"

#include <QTemporaryDir>

namespace loco {
namespace {

using exporttest::kSourceDir;

exporttest::Run loco(const QStringList &arguments)
{
    return exporttest::run(QStringLiteral(LOCO_BIN), arguments, kSourceDir);
}

QString waveGait(const QTemporaryDir &dir, const QString &robot)
{
    const QString path = dir.filePath(QStringLiteral("wave.json"));
    const exporttest::Run made = loco({QStringLiteral("gait"), QStringLiteral("wave"), robot,
                                       QStringLiteral("--no-score"), QStringLiteral("--out"), path});
    EXPECT_EQ(made.exitCode, 0) << made.err.toStdString();
    return path;
}

TEST(ExportCli, UrdfGoesToStdoutOrAFile)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString robot = QStringLiteral("robots/cross.grid");
    const exporttest::Run out = loco({QStringLiteral("export"), QStringLiteral("urdf"), robot});
    ASSERT_EQ(out.exitCode, 0) << out.err.toStdString();
    EXPECT_EQ(out.out.toStdString(), organismToUrdf(exporttest::robot(kSourceDir + QLatin1Char('/') + robot)));
    EXPECT_TRUE(out.err.isEmpty()) << out.err.toStdString();

    const QString file = dir.filePath(QStringLiteral("cross.urdf"));
    const exporttest::Run toFile = loco({QStringLiteral("export"), QStringLiteral("urdf"), robot, QStringLiteral("--out"), file});
    ASSERT_EQ(toFile.exitCode, 0) << toFile.err.toStdString();
    EXPECT_TRUE(toFile.out.isEmpty());
    QFile written(file);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    EXPECT_EQ(written.readAll(), out.out);
}

TEST(ExportCli, MjcfGoesToStdoutOrAFile)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString robot = QStringLiteral("robots/snake5.grid");
    const exporttest::Run out = loco({QStringLiteral("export"), QStringLiteral("mjcf"), robot});
    ASSERT_EQ(out.exitCode, 0) << out.err.toStdString();
    EXPECT_EQ(out.out.toStdString(), organismToMjcf(exporttest::robot(kSourceDir + QLatin1Char('/') + robot)));
    EXPECT_TRUE(out.err.isEmpty()) << out.err.toStdString();

    const QString file = dir.filePath(QStringLiteral("snake5.xml"));
    const exporttest::Run toFile = loco({QStringLiteral("export"), QStringLiteral("mjcf"), robot, QStringLiteral("--out"), file});
    ASSERT_EQ(toFile.exitCode, 0) << toFile.err.toStdString();
    EXPECT_TRUE(toFile.out.isEmpty());
    QFile written(file);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly));
    EXPECT_EQ(written.readAll(), out.out);
}

TEST(ExportCli, CFromAWaveGaitCompiles)
{
    const QString cc = QStandardPaths::findExecutable(QStringLiteral("gcc"));
    ASSERT_FALSE(cc.isEmpty()) << "the C export test needs gcc";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString gait = waveGait(dir, QStringLiteral("robots/snake5.grid"));
    const QString source = dir.filePath(QStringLiteral("gait.c"));
    const exporttest::Run exported = loco({QStringLiteral("export"), QStringLiteral("c"), gait, QStringLiteral("--robot"),
                                           QStringLiteral("robots/snake5.grid"), QStringLiteral("--out"), source});
    ASSERT_EQ(exported.exitCode, 0) << exported.err.toStdString();
    QFile file(source);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    EXPECT_TRUE(text.contains("from the gait wave.json")) << "the file name, not the machine's directories";
    EXPECT_FALSE(text.contains(dir.path().toUtf8()));
    EXPECT_TRUE(text.contains("method \"wave c=-3"));
    const exporttest::Run build = exporttest::run(
        cc, {QStringLiteral("-std=c99"), QStringLiteral("-Wall"), QStringLiteral("-Wextra"), QStringLiteral("-Werror"),
             QStringLiteral("-pedantic"), QStringLiteral("-DLOCO_GAIT_MAIN"), source, QStringLiteral("-o"),
             dir.filePath(QStringLiteral("gait")), QStringLiteral("-lm")});
    ASSERT_EQ(build.exitCode, 0) << build.err.toStdString();
    const exporttest::Run run = exporttest::run(dir.filePath(QStringLiteral("gait")), {QStringLiteral("1")});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.out.count('\n'), 101) << "1 s at dt 0.01: t = 0 and 100 steps";

    // Without --robot the gait alone is enough; stdout is the same text.
    const exporttest::Run stdoutRun = loco({QStringLiteral("export"), QStringLiteral("c"), gait});
    EXPECT_EQ(stdoutRun.exitCode, 0) << stdoutRun.err.toStdString();
    EXPECT_EQ(stdoutRun.out, text);
}

TEST(ExportCli, BadRobotFileIsBadInputWithItsLocation)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString bad = dir.filePath(QStringLiteral("bad.grid"));
    ASSERT_TRUE(exporttest::writeFile(bad, "name: bad\n>>x\n"));
    for (const QString &format : {QStringLiteral("urdf"), QStringLiteral("mjcf")}) {
        const exporttest::Run run = loco({QStringLiteral("export"), format, bad});
        EXPECT_EQ(run.exitCode, 2) << format.toStdString();
        EXPECT_TRUE(run.out.isEmpty());
        EXPECT_TRUE(run.err.startsWith((bad + QStringLiteral(":2:3: unknown character 'x'")).toUtf8())) << run.err.toStdString();

        const exporttest::Run missing = loco({QStringLiteral("export"), format, dir.filePath(QStringLiteral("none.grid"))});
        EXPECT_EQ(missing.exitCode, 2);
        EXPECT_TRUE(missing.err.contains("none.grid: cannot open")) << missing.err.toStdString();
    }
}

TEST(ExportCli, GaitForAnotherRobotIsRefused)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString gait = waveGait(dir, QStringLiteral("robots/snake5.grid"));
    const QString out = dir.filePath(QStringLiteral("gait.c"));
    const exporttest::Run run = loco({QStringLiteral("export"), QStringLiteral("c"), gait, QStringLiteral("--robot"),
                                      QStringLiteral("robots/snake3.grid"), QStringLiteral("--out"), out});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.startsWith(gait.toUtf8())) << run.err.toStdString();
    EXPECT_TRUE(run.err.contains("snake5") && run.err.contains("snake3")) << run.err.toStdString();
    EXPECT_FALSE(QFile::exists(out)) << "nothing written on bad input";
}

TEST(ExportCli, MalformedGaitIsBadInputWithLineAndColumn)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString gait = dir.filePath(QStringLiteral("broken.json"));
    ASSERT_TRUE(exporttest::writeFile(gait, "{\n  \"format\": \"locostudio-gait\",\n  oops\n}\n"));
    const exporttest::Run run = loco({QStringLiteral("export"), QStringLiteral("c"), gait});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_TRUE(run.err.startsWith((gait + QStringLiteral(":3:")).toUtf8())) << run.err.toStdString();
    EXPECT_TRUE(run.out.isEmpty());
}

TEST(ExportCli, UsageErrorsAndUnwritableOutput)
{
    for (const QStringList &args : {QStringList{QStringLiteral("export")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("stl"), QStringLiteral("robots/snake5.grid")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("urdf")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("urdf"), QStringLiteral("robots/snake5.grid"),
                                                QStringLiteral("robots/snake3.grid")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("mjcf")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("mjcf"), QStringLiteral("robots/snake5.grid"),
                                                QStringLiteral("--robot"), QStringLiteral("robots/snake5.grid")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("c")},
                                    QStringList{QStringLiteral("export"), QStringLiteral("urdf"), QStringLiteral("--bogus")}}) {
        const exporttest::Run run = loco(args);
        EXPECT_EQ(run.exitCode, 2) << args.join(QLatin1Char(' ')).toStdString();
        EXPECT_TRUE(run.err.contains("loco export:")) << run.err.toStdString();
    }
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const exporttest::Run unwritable = loco({QStringLiteral("export"), QStringLiteral("urdf"), QStringLiteral("robots/snake5.grid"),
                                             QStringLiteral("--out"), dir.filePath(QStringLiteral("no/such/dir/x.urdf"))});
    EXPECT_EQ(unwritable.exitCode, 1) << unwritable.err.toStdString();

    const exporttest::Run help = loco({QStringLiteral("export"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains("urdf")) << help.out.toStdString();
    EXPECT_TRUE(help.out.contains("mjcf ROBOT")) << help.out.toStdString();
}

} // namespace
} // namespace loco
