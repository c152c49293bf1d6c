// SPDX-License-Identifier: GPL-3.0-or-later
// `loco` on a machine without a display: every verb runs, and only the verbs
// that draw figures (report, and experiment when it writes its report)
// create a QApplication, on the offscreen platform they pick themselves.
#include "clirunner.h"

#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace loco {
namespace {

using namespace loco::clitest;

QProcessEnvironment noDisplay()
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        environment.remove(QLatin1String(name));
    return environment;
}

Result run(const QStringList &arguments, const QProcessEnvironment &environment)
{
    const testsupport::ProcessRun r =
        testsupport::runBounded(QStringLiteral(LOCO_BIN), arguments, 120000, kSourceDir, environment);
    EXPECT_TRUE(r.exitedNormally) << arguments.join(QLatin1Char(' ')).toStdString();
    return {r.exitCode, QString::fromUtf8(r.out), QString::fromUtf8(r.err)};
}

// With QT_QPA_PLATFORM=xcb and no display, constructing a QApplication
// aborts ("could not connect to display"): these verbs succeeding proves
// they never construct one.
TEST(CliHeadless, VerbsThatDrawNothingNeverCreateAGuiApplication)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QProcessEnvironment xcbWithoutDisplay = noDisplay();
    xcbWithoutDisplay.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("xcb"));
    const QString robots = dir.filePath(QStringLiteral("robots"));
    ASSERT_TRUE(QDir().mkpath(robots));
    ASSERT_TRUE(QFile::copy(kSourceDir + QStringLiteral("/robots/snake3.grid"), robots + QStringLiteral("/snake3.grid")));
    const QString wave = dir.filePath(QStringLiteral("wave.json"));
    const std::vector<QStringList> verbs = {
        {QStringLiteral("validate"), QStringLiteral("robots/snake3.grid")},
        {QStringLiteral("info"), QStringLiteral("robots/snake3.grid")},
        {QStringLiteral("gait"), QStringLiteral("wave"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--out"), wave},
        {QStringLiteral("simulate"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--gait"), wave,
         QStringLiteral("--seconds"), QStringLiteral("1")},
        {QStringLiteral("optimize"), QStringLiteral("robots/snake3.grid"), QStringLiteral("--cpg"), QStringLiteral("sine"),
         QStringLiteral("--method"), QStringLiteral("pso"), QStringLiteral("--iterations"), QStringLiteral("1"),
         QStringLiteral("--seconds"), QStringLiteral("1")},
        {QStringLiteral("bench"), QStringLiteral("sim"), QStringLiteral("--quick"), QStringLiteral("--robots"), robots},
    };
    for (const QStringList &verb : verbs) {
        const Result r = run(verb, xcbWithoutDisplay);
        EXPECT_EQ(r.exitCode, 0) << verb.join(QLatin1Char(' ')).toStdString() << "\n" << r.err.toStdString();
    }
}

TEST(CliHeadless, TheReportVerbsDrawOffscreenByThemselves)
{
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString spec = writeTemp(dir, QStringLiteral("tiny.json"), R"({"name": "tiny", "kind": "comparison",
 "robots": ["snake3"], "cpgs": ["sine"], "methods": ["pso"], "budget": {"iterations": 1}, "seconds": 1})");
    const QString study = dir.filePath(QStringLiteral("study"));
    const Result experiment =
        run({QStringLiteral("experiment"), spec, QStringLiteral("--out"), study, QStringLiteral("--threads"), QStringLiteral("1")},
            noDisplay());
    ASSERT_EQ(experiment.exitCode, 0) << experiment.err.toStdString();
    EXPECT_TRUE(QFile::exists(study + QStringLiteral("/report.html")));
    QFile::remove(study + QStringLiteral("/report.html"));
    const Result report = run({QStringLiteral("report"), study}, noDisplay());
    ASSERT_EQ(report.exitCode, 0) << report.err.toStdString();
    EXPECT_TRUE(QFile::exists(study + QStringLiteral("/report.html")));
    EXPECT_FALSE(QDir(study + QStringLiteral("/figures")).entryList({QStringLiteral("*.png")}).isEmpty());
}

} // namespace
} // namespace loco
